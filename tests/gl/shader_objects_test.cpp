// Shader and program objects, uniforms, generic attributes and vertex array objects through the
// C entry points, in this process: info logs, the errors GL names for misuse, the deletion
// rules, the active-variable queries and uniform values read back.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "facet/gl/context.hpp"
#include "support/gl_surface.hpp"

namespace {

using facet::testing::Surface;

GLuint compiled(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  return s;
}

GLint shader_int(GLuint s, GLenum pname) {
  GLint v = -1;
  glGetShaderiv(s, pname, &v);
  return v;
}

GLint program_int(GLuint p, GLenum pname) {
  GLint v = -1;
  glGetProgramiv(p, pname, &v);
  return v;
}

std::string shader_log(GLuint s) {
  std::string log(static_cast<std::size_t>(std::max(shader_int(s, GL_INFO_LOG_LENGTH), 1)), '\0');
  GLsizei n = 0;
  glGetShaderInfoLog(s, static_cast<GLsizei>(log.size()), &n, log.data());
  log.resize(static_cast<std::size_t>(n));
  return log;
}

std::string program_log(GLuint p) {
  std::string log(static_cast<std::size_t>(std::max(program_int(p, GL_INFO_LOG_LENGTH), 1)), '\0');
  GLsizei n = 0;
  glGetProgramInfoLog(p, static_cast<GLsizei>(log.size()), &n, log.data());
  log.resize(static_cast<std::size_t>(n));
  return log;
}

GLuint linked(const char* vs, const char* fs) {
  const GLuint p = glCreateProgram();
  glAttachShader(p, compiled(GL_VERTEX_SHADER, vs));
  glAttachShader(p, compiled(GL_FRAGMENT_SHADER, fs));
  glLinkProgram(p);
  return p;
}

const char* kVertex = R"(#version 130
in vec4 position;
in vec3 normal;
uniform mat4 mvp;
uniform vec3 tint[3];
uniform bool flip;
out vec3 n;
void main() { n = flip ? -normal : normal * tint[1]; gl_Position = mvp * position; })";
const char* kFragment = R"(#version 130
in vec3 n;
uniform float gain;
uniform vec3 tint[3];
void main() { gl_FragColor = vec4(n * gain + tint[2], 1.0); })";

TEST(GlShaders, ACompileErrorIsInTheLogWithItsLine) {
  Surface s(4, 4);
  const GLuint shader =
      compiled(GL_FRAGMENT_SHADER, "#version 120\nvoid main() {\n  gl_FragColor = oops;\n}\n");
  EXPECT_EQ(shader_int(shader, GL_COMPILE_STATUS), GL_FALSE);
  EXPECT_NE(shader_log(shader).find("0:3: 'oops'"), std::string::npos) << shader_log(shader);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));  // compile errors are no GL errors
  // A program with it does not link, and using it is an error.
  const GLuint p = glCreateProgram();
  glAttachShader(p, shader);
  glAttachShader(p, compiled(GL_VERTEX_SHADER, "void main() { gl_Position = ftransform(); }"));
  glLinkProgram(p);
  EXPECT_EQ(program_int(p, GL_LINK_STATUS), GL_FALSE);
  EXPECT_FALSE(program_log(p).empty());
  glUseProgram(p);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST(GlShaders, TheSameSourcesCompileAndLinkOnceInAContext) {
  Surface s(4, 4);
  const char* vs = "void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; }";
  const char* fs = "void main() { gl_FragColor = gl_Color.bgra; }";
  const GLuint p = linked(vs, fs), q = linked(vs, fs);
  ASSERT_EQ(program_int(p, GL_LINK_STATUS), GL_TRUE);
  ASSERT_EQ(program_int(q, GL_LINK_STATUS), GL_TRUE);
  facet::gl::ShaderObjects& objects = facet::gl::current_context()->shader_objects;
  // One compiled program for both, each with its own uniform values.
  EXPECT_EQ(objects.program(p)->program, objects.program(q)->program);
  // Other bindings link anew.
  const GLuint r = glCreateProgram();
  glAttachShader(r, compiled(GL_VERTEX_SHADER, vs));
  glAttachShader(r, compiled(GL_FRAGMENT_SHADER, fs));
  glBindAttribLocation(r, 3, "unused");
  glLinkProgram(r);
  EXPECT_NE(objects.program(r)->program, objects.program(p)->program);
  // A compile that failed fails again with its log.
  const char* bad = "void main() { gl_FragColor = oops; }";
  const GLuint a = compiled(GL_FRAGMENT_SHADER, bad), b = compiled(GL_FRAGMENT_SHADER, bad);
  EXPECT_EQ(shader_int(b, GL_COMPILE_STATUS), GL_FALSE);
  EXPECT_EQ(shader_log(a), shader_log(b));
  EXPECT_NE(shader_log(b).find("'oops'"), std::string::npos);
}

TEST(GlShaders, LinkingMatchesTheVaryingsByName) {
  Surface s(4, 4);
  const GLuint p =
      linked("#version 130\nout vec3 a;\nvoid main() { a = vec3(1.0); gl_Position = vec4(0.0); }",
             "#version 130\nin vec3 b;\nvoid main() { gl_FragColor = vec4(b, 1.0); }");
  EXPECT_EQ(program_int(p, GL_LINK_STATUS), GL_FALSE);
  EXPECT_NE(program_log(p).find("'b'"), std::string::npos) << program_log(p);
  const GLuint q =
      linked("#version 130\nout vec2 a;\nvoid main() { a = vec2(1.0); gl_Position = vec4(0.0); }",
             "#version 130\nin vec3 a;\nvoid main() { gl_FragColor = vec4(a, 1.0); }");
  EXPECT_EQ(program_int(q, GL_LINK_STATUS), GL_FALSE);
  EXPECT_NE(program_log(q).find("vec2"), std::string::npos) << program_log(q);
}

TEST(GlShaders, ReportsTheActiveUniformsAndAttributes) {
  Surface s(4, 4);
  const GLuint p = linked(kVertex, kFragment);
  ASSERT_EQ(program_int(p, GL_LINK_STATUS), GL_TRUE) << program_log(p);
  EXPECT_EQ(program_int(p, GL_ACTIVE_UNIFORMS), 4);  // mvp, tint, flip, gain
  EXPECT_EQ(program_int(p, GL_ACTIVE_ATTRIBUTES), 2);
  bool saw_tint = false;
  for (GLuint i = 0; i < 4; ++i) {
    char name[32];
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(p, i, sizeof name, nullptr, &size, &type, name);
    if (std::string(name) == "tint[0]") {
      saw_tint = true;
      EXPECT_EQ(size, 3);
      EXPECT_EQ(type, static_cast<GLenum>(GL_FLOAT_VEC3));
    }
    if (std::string(name) == "mvp") {
      EXPECT_EQ(type, static_cast<GLenum>(GL_FLOAT_MAT4));
    }
    if (std::string(name) == "flip") {
      EXPECT_EQ(type, static_cast<GLenum>(GL_BOOL));
    }
  }
  EXPECT_TRUE(saw_tint);
  EXPECT_EQ(glGetUniformLocation(p, "tint[2]"), glGetUniformLocation(p, "tint") + 2);
  EXPECT_EQ(glGetUniformLocation(p, "tint[3]"), -1);
  EXPECT_EQ(glGetUniformLocation(p, "mvp[0]"), -1);
  EXPECT_NE(glGetAttribLocation(p, "normal"), glGetAttribLocation(p, "position"));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlShaders, UniformsReadBackAsSetInEitherStage) {
  Surface s(4, 4);
  const GLuint p = linked(kVertex, kFragment);
  glUseProgram(p);
  // Transposed: rows given, columns stored.
  const GLfloat rows[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  glUniformMatrix4fv(glGetUniformLocation(p, "mvp"), 1, GL_TRUE, rows);
  std::array<GLfloat, 16> m{};
  glGetUniformfv(p, glGetUniformLocation(p, "mvp"), m.data());
  EXPECT_EQ(m[1], 5);  // column 0, row 1
  EXPECT_EQ(m[4], 2);  // column 1, row 0
  const GLfloat tints[6] = {1, 2, 3, 4, 5, 6};
  glUniform3fv(glGetUniformLocation(p, "tint[1]"), 2, tints);
  std::array<GLfloat, 3> t{};
  glGetUniformfv(p, glGetUniformLocation(p, "tint[2]"), t.data());
  EXPECT_EQ(t[2], 6);
  glUniform1i(glGetUniformLocation(p, "flip"), 7);  // a bool takes an int, as 1
  GLint flip = 0;
  glGetUniformiv(p, glGetUniformLocation(p, "flip"), &flip);
  EXPECT_EQ(flip, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glUniform1i(glGetUniformLocation(p, "gain"), 1);  // an int for a float
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glUniform1fv(glGetUniformLocation(p, "gain"), 2, tints);  // count 2 for no array
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glUseProgram(0);
  glUniform1f(glGetUniformLocation(p, "gain"), 1);  // no program in use
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST(GlShaders, DeletedObjectsLastWhileInUse) {
  Surface s(4, 4);
  const GLuint vs = compiled(GL_VERTEX_SHADER, "void main() { gl_Position = ftransform(); }");
  const GLuint fs = compiled(GL_FRAGMENT_SHADER, "void main() { gl_FragColor = vec4(1.0); }");
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  EXPECT_EQ(glIsShader(vs), GL_TRUE);  // still attached
  EXPECT_EQ(shader_int(vs, GL_DELETE_STATUS), GL_TRUE);
  glDetachShader(p, vs);
  EXPECT_EQ(glIsShader(vs), GL_FALSE);
  glUseProgram(p);
  glDeleteProgram(p);
  EXPECT_EQ(glIsProgram(p), GL_TRUE);  // still current
  GLint current = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  EXPECT_EQ(static_cast<GLuint>(current), p);
  glUseProgram(0);
  EXPECT_EQ(glIsProgram(p), GL_FALSE);
  EXPECT_EQ(glIsShader(fs), GL_TRUE);  // not deleted, only detached with its program
  glAttachShader(p, fs);               // the program is gone
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glGetShaderiv(p, GL_COMPILE_STATUS, &current);  // a name that is no shader
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
}

TEST(GlShaders, VertexArrayObjectsKeepTheirOwnArrays) {
  Surface s(4, 4);
  GLuint vao[2];
  glGenVertexArrays(2, vao);
  glBindVertexArray(vao[0]);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_SHORT, GL_TRUE, 12, nullptr);
  glBindVertexArray(vao[1]);
  GLint enabled = -1;
  glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
  EXPECT_EQ(enabled, GL_FALSE);
  glBindVertexArray(vao[0]);
  GLint size = 0, type = 0, normalized = 0;
  glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
  glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_SIZE, &size);
  glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_TYPE, &type);
  glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, &normalized);
  EXPECT_EQ(enabled, GL_TRUE);
  EXPECT_EQ(size, 3);
  EXPECT_EQ(type, GL_SHORT);
  EXPECT_EQ(normalized, GL_TRUE);
  EXPECT_EQ(glIsVertexArray(vao[0]), GL_TRUE);
  glDeleteVertexArrays(1, &vao[0]);
  GLint binding = -1;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &binding);
  EXPECT_EQ(binding, 0);
  glBindVertexArray(vao[0]);  // deleted
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glVertexAttribPointer(16, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glVertexAttribPointer(0, 5, GL_FLOAT, GL_FALSE, 0, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glVertexAttrib3f(1, 0.5f, 0.25f, 2);
  std::array<GLfloat, 4> current{};
  glGetVertexAttribfv(1, GL_CURRENT_VERTEX_ATTRIB, current.data());
  EXPECT_EQ(current, (std::array<GLfloat, 4>{0.5f, 0.25f, 2, 1}));
}

}  // namespace
