// Facet's lighting equation as a GLSL 1.20 program, for OSMesa.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <string>
#include <vector>

#include "facet/core/error.hpp"
#include "reference/osmesa_reference.hpp"

namespace facet::reference {
namespace {

// The GL 2.0 entry points the program needs, from OSMesa.
struct Gl20 {
  PFNGLCREATESHADERPROC CreateShader;
  PFNGLSHADERSOURCEPROC ShaderSource;
  PFNGLCOMPILESHADERPROC CompileShader;
  PFNGLGETSHADERIVPROC GetShaderiv;
  PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog;
  PFNGLCREATEPROGRAMPROC CreateProgram;
  PFNGLATTACHSHADERPROC AttachShader;
  PFNGLBINDATTRIBLOCATIONPROC BindAttribLocation;
  PFNGLLINKPROGRAMPROC LinkProgram;
  PFNGLGETPROGRAMIVPROC GetProgramiv;
  PFNGLUSEPROGRAMPROC UseProgram;
  PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation;
  PFNGLUNIFORM1IPROC Uniform1i;
  PFNGLUNIFORM1FVPROC Uniform1fv;
  PFNGLUNIFORM3FVPROC Uniform3fv;
  PFNGLUNIFORM4FVPROC Uniform4fv;
  PFNGLUNIFORMMATRIX3FVPROC UniformMatrix3fv;
  PFNGLUNIFORMMATRIX4FVPROC UniformMatrix4fv;
  PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer;
  PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray;

  Gl20() {
    load(CreateShader, "glCreateShader");
    load(ShaderSource, "glShaderSource");
    load(CompileShader, "glCompileShader");
    load(GetShaderiv, "glGetShaderiv");
    load(GetShaderInfoLog, "glGetShaderInfoLog");
    load(CreateProgram, "glCreateProgram");
    load(AttachShader, "glAttachShader");
    load(BindAttribLocation, "glBindAttribLocation");
    load(LinkProgram, "glLinkProgram");
    load(GetProgramiv, "glGetProgramiv");
    load(UseProgram, "glUseProgram");
    load(GetUniformLocation, "glGetUniformLocation");
    load(Uniform1i, "glUniform1i");
    load(Uniform1fv, "glUniform1fv");
    load(Uniform3fv, "glUniform3fv");
    load(Uniform4fv, "glUniform4fv");
    load(UniformMatrix3fv, "glUniformMatrix3fv");
    load(UniformMatrix4fv, "glUniformMatrix4fv");
    load(VertexAttribPointer, "glVertexAttribPointer");
    load(EnableVertexAttribArray, "glEnableVertexAttribArray");
  }

  template <typename F>
  static void load(F& f, const char* name) {
    f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
    if (!f) throw Error(ErrorKind::kIo, std::string("osmesa: no ") + name);
  }
};

constexpr const char* kVertexShader = R"(#version 120
attribute vec3 position;
attribute vec3 normal;
uniform mat4 projection;
uniform mat4 modelview;
uniform mat3 normal_matrix;
varying vec3 eye_position;
varying vec3 eye_normal;
void main() {
  vec4 eye = modelview * vec4(position, 1.0);
  eye_position = eye.xyz / eye.w;
  eye_normal = normal_matrix * normal;
  gl_Position = projection * eye;
}
)";

// LIGHTS is defined in front of this text. Directional lights have w = 0 and a unit direction;
// point lights w = 1 and their eye position.
constexpr const char* kFragmentShader = R"(
uniform vec4 light_position[LIGHTS];
uniform vec3 light_ambient[LIGHTS];
uniform vec3 light_diffuse[LIGHTS];
uniform vec3 light_specular[LIGHTS];
uniform vec3 light_attenuation[LIGHTS];
uniform vec3 spot_direction[LIGHTS];
uniform float spot_cos_cutoff[LIGHTS];
uniform float spot_exponent[LIGHTS];
uniform vec3 base;
uniform float shininess;
uniform float alpha;
uniform int local_viewer;
uniform int phong_reflection;
varying vec3 eye_position;
varying vec3 eye_normal;
void main() {
  float length_n = length(eye_normal);
  vec3 n = length_n > 0.0 ? eye_normal / length_n : vec3(0.0, 0.0, 1.0);
  vec3 v = vec3(0.0, 0.0, 1.0);
  if (local_viewer != 0 && length(eye_position) > 0.0) v = normalize(-eye_position);
  vec3 color = base;
  for (int i = 0; i < LIGHTS; ++i) {
    vec3 l = light_position[i].xyz;
    float attenuation = 1.0;
    if (light_position[i].w != 0.0) {
      vec3 to_light = l - eye_position;
      float d = length(to_light);
      l = d > 0.0 ? to_light / d : n;
      vec3 a = light_attenuation[i];
      attenuation = 1.0 / (a.x + a.y * d + a.z * d * d);
    }
    if (spot_cos_cutoff[i] > -1.0) {
      float c = dot(-l, spot_direction[i]);
      attenuation *= c >= spot_cos_cutoff[i] ? pow(max(c, 0.0), spot_exponent[i]) : 0.0;
    }
    float l_dot_n = dot(l, n);
    vec3 c = light_ambient[i] + light_diffuse[i] * max(l_dot_n, 0.0);
    if (l_dot_n > 0.0) {
      float cosine;
      if (phong_reflection != 0) {
        cosine = dot(v, 2.0 * l_dot_n * n - l);
      } else {
        vec3 h = l + v;
        float length_h = length(h);
        cosine = length_h > 0.0 ? dot(n, h) / length_h : 0.0;
      }
      c += light_specular[i] * (shininess == 0.0 ? 1.0 : pow(max(cosine, 0.0), shininess));
    }
    color += attenuation * c;
  }
  gl_FragColor = vec4(clamp(color, 0.0, 1.0), alpha);
}
)";

GLuint compile(const Gl20& gl, GLenum type, const std::string& source) {
  const GLuint shader = gl.CreateShader(type);
  const char* text = source.c_str();
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw Error(ErrorKind::kIo, std::string("osmesa: the Phong shader: ") + log);
  }
  return shader;
}

}  // namespace

void use_osmesa_phong(const OsmesaPhongInputs& in) {
  if (in.lighting.lights.empty() || in.lighting.lights.size() > 8)
    throw Error(ErrorKind::kInvalidArgument, "osmesa: the Phong program takes 1 to 8 lights");
  const Gl20 gl;
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, compile(gl, GL_VERTEX_SHADER, kVertexShader));
  gl.AttachShader(
      program, compile(gl, GL_FRAGMENT_SHADER,
                       "#version 120\n#define LIGHTS " + std::to_string(in.lighting.lights.size()) +
                           "\n" + kFragmentShader));
  gl.BindAttribLocation(program, 0, "position");
  gl.BindAttribLocation(program, 1, "normal");
  gl.LinkProgram(program);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw Error(ErrorKind::kIo, "osmesa: the Phong program does not link");
  gl.UseProgram(program);
  const auto at = [&](const char* name) { return gl.GetUniformLocation(program, name); };
  gl.UniformMatrix4fv(at("projection"), 1, GL_FALSE, &in.projection[0][0]);
  gl.UniformMatrix4fv(at("modelview"), 1, GL_FALSE, &in.modelview[0][0]);
  gl.UniformMatrix3fv(at("normal_matrix"), 1, GL_FALSE, &in.normal_matrix[0][0]);
  // The prepared lighting (lighting.hpp) supplies the products and unit vectors.
  const shading::SurfaceLighting& s = in.lighting;
  std::vector<glm::vec4> position;
  std::vector<glm::vec3> ambient, diffuse, specular, attenuation, spot;
  std::vector<float> cutoff, exponent;
  for (const shading::LightTerms& l : s.lights) {
    position.emplace_back(l.position, l.directional ? 0 : 1);
    ambient.push_back(l.ambient);
    diffuse.push_back(l.diffuse);
    specular.push_back(l.specular);
    attenuation.emplace_back(l.constant, l.linear, l.quadratic);
    spot.push_back(l.spot_direction);
    cutoff.push_back(l.spot ? l.spot_cos_cutoff : -2.0f);
    exponent.push_back(l.spot_exponent);
  }
  const auto n = static_cast<GLsizei>(s.lights.size());
  gl.Uniform4fv(at("light_position"), n, &position[0][0]);
  gl.Uniform3fv(at("light_ambient"), n, &ambient[0][0]);
  gl.Uniform3fv(at("light_diffuse"), n, &diffuse[0][0]);
  gl.Uniform3fv(at("light_specular"), n, &specular[0][0]);
  gl.Uniform3fv(at("light_attenuation"), n, &attenuation[0][0]);
  gl.Uniform3fv(at("spot_direction"), n, &spot[0][0]);
  gl.Uniform1fv(at("spot_cos_cutoff"), n, cutoff.data());
  gl.Uniform1fv(at("spot_exponent"), n, exponent.data());
  gl.Uniform3fv(at("base"), 1, &s.base[0]);
  gl.Uniform1fv(at("shininess"), 1, &s.shininess);
  gl.Uniform1fv(at("alpha"), 1, &s.alpha);
  gl.Uniform1i(at("local_viewer"), s.local_viewer ? 1 : 0);
  gl.Uniform1i(at("phong_reflection"), s.reflection == shading::ReflectionModel::kPhong ? 1 : 0);
  gl.EnableVertexAttribArray(0);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, in.position_stride, in.positions);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, in.normal_stride, in.normals);
}

ImageRgba8 osmesa_phong(int width, int height, const OsmesaLitScene& scene, glm::vec4 clear_color) {
  const shading::SurfaceLighting lighting =
      shading::prepare_lighting(scene.model, scene.lights, scene.material);
  return render_in_osmesa(width, height, [&] {
    glEnable(GL_DEPTH_TEST);
    OsmesaPhongInputs in{.positions = scene.positions.data(),
                         .normals = scene.normals.data(),
                         .projection = scene.projection,
                         .modelview = scene.modelview,
                         .normal_matrix = glm::transpose(glm::inverse(glm::mat3(scene.modelview))),
                         .lighting = lighting};
    use_osmesa_phong(in);
    glClearColor(clear_color.r, clear_color.g, clear_color.b, clear_color.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (scene.indices.empty()) return;
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(scene.indices.size()), GL_UNSIGNED_INT,
                   scene.indices.data());
  });
}

}  // namespace facet::reference
