// Shader and program objects (GL 2.0 §2.15.1–2.15.2, §6.1.14): creating, compiling (through
// glsl::compile), attaching, linking (glsl::link), using, validating and deleting them, and
// their queries. Compile and link errors go to the info logs, never to the GL error.
#include <algorithm>
#include <cstring>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "facet/gl/shader_objects.hpp"

namespace facet::gl {

GLuint ShaderObjects::create_shader(GLenum type) {
  const GLuint name = next_++;
  shaders_[name].type = type;
  return name;
}

GLuint ShaderObjects::create_program() {
  const GLuint name = next_++;
  programs_[name];
  return name;
}

ShaderObject* ShaderObjects::shader(GLuint name) {
  const auto it = shaders_.find(name);
  return it == shaders_.end() ? nullptr : &it->second;
}

ProgramObject* ShaderObjects::program(GLuint name) {
  const auto it = programs_.find(name);
  return it == programs_.end() ? nullptr : &it->second;
}

const CompiledShader& ShaderObjects::compile(GLenum type, const std::vector<std::string>& sources) {
  auto key = std::make_pair(type, sources);
  if (const auto it = compiled_.find(key); it != compiled_.end()) return it->second;
  if (compiled_.size() >= kCacheSize) compiled_.clear();
  glsl::CompileResult r = glsl::compile(
      type == GL_VERTEX_SHADER ? glsl::Stage::kVertex : glsl::Stage::kFragment, sources);
  CompiledShader c{nullptr, std::move(r.log)};
  if (r.shader) c.shader = std::make_shared<const glsl::Shader>(std::move(*r.shader));
  return compiled_.emplace(std::move(key), std::move(c)).first->second;
}

glsl::LinkResult ShaderObjects::link(const std::shared_ptr<const glsl::Shader>& vertex,
                                     const std::shared_ptr<const glsl::Shader>& fragment,
                                     const glsl::LinkOptions& bindings) {
  LinkKey key{vertex.get(), fragment.get(), bindings.attribute_locations,
              bindings.fragment_data_locations};
  if (const auto it = linked_.find(key); it != linked_.end()) return it->second;
  glsl::LinkResult r = glsl::link(vertex, fragment, bindings);
  if (r.program == nullptr) return r;
  if (linked_.size() >= kCacheSize) linked_.clear();
  linked_.emplace(std::move(key), r);
  return r;
}

namespace {

// The shader `name` names, or null after the error GL gives: INVALID_OPERATION where it names
// a program, INVALID_VALUE where nothing.
ShaderObject* find_shader(Context& c, GLuint name) {
  if (ShaderObject* s = c.shader_objects.shader(name)) return s;
  c.error(c.shader_objects.program(name) != nullptr ? GL_INVALID_OPERATION : GL_INVALID_VALUE,
          "not the name of a shader");
  return nullptr;
}

ProgramObject* find_program(Context& c, GLuint name) {
  if (ProgramObject* p = c.shader_objects.program(name)) return p;
  c.error(c.shader_objects.shader(name) != nullptr ? GL_INVALID_OPERATION : GL_INVALID_VALUE,
          "not the name of a program");
  return nullptr;
}

// A shader marked for deletion goes once no program has it.
void release(Context& c, GLuint name) {
  ShaderObject* s = c.shader_objects.shader(name);
  if (s != nullptr && s->delete_pending && s->attachments == 0)
    c.shader_objects.remove_shader(name);
}

void delete_program(Context& c, GLuint name) {
  ProgramObject* p = c.shader_objects.program(name);
  if (p == nullptr) return;
  const std::vector<GLuint> attached = p->attached;
  c.shader_objects.remove_program(name);
  for (GLuint s : attached) {
    if (ShaderObject* shader = c.shader_objects.shader(s)) --shader->attachments;
    release(c, s);
  }
}

// Copies `text` into buf as glGet*InfoLog and glGetShaderSource do: at most bufSize − 1
// characters and a terminating zero, the count written (without it) to *length.
void copy_text(Context& c, const std::string& text, GLsizei buf_size, GLsizei* length,
               GLchar* buf) {
  if (buf_size < 0) return c.error(GL_INVALID_VALUE, "bufSize is negative");
  GLsizei n = 0;
  if (buf_size > 0 && buf != nullptr) {
    n = static_cast<GLsizei>(
        std::min<std::size_t>(text.size(), static_cast<std::size_t>(buf_size - 1)));
    std::memcpy(buf, text.data(), static_cast<std::size_t>(n));
    buf[n] = '\0';
  }
  if (length != nullptr) *length = n;
}

GLint text_length(const std::string& text) {
  return text.empty() ? 0 : static_cast<GLint>(text.size() + 1);
}

void link(Context& c, ProgramObject& p) {
  p.linked = false;
  p.validated = false;
  p.log.clear();
  std::shared_ptr<const glsl::Shader> vertex, fragment;
  for (GLuint s : p.attached) {
    const ShaderObject* shader = c.shader_objects.shader(s);
    if (shader == nullptr) continue;
    if (!shader->compiled || shader->shader == nullptr) {
      p.log = "error: an attached shader is not compiled\n";
      return;
    }
    auto& slot = shader->type == GL_VERTEX_SHADER ? vertex : fragment;
    if (slot != nullptr) {
      p.log = "error: Facet links one shader of each stage, not several\n";
      return;
    }
    slot = shader->shader;
  }
  glsl::LinkResult r = c.shader_objects.link(vertex, fragment, p.bindings);
  p.log = r.log;
  if (r.program == nullptr) return;
  p.program = std::move(r.program);
  p.linked = true;
  // Uniforms start at 0 (samplers at unit 0).
  p.vertex_uniforms.assign(p.program->vertex().code.slot_count(glsl::Storage::kUniform), 0);
  p.fragment_uniforms.assign(p.program->fragment().code.slot_count(glsl::Storage::kUniform), 0);
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

GLuint glCreateShader(GLenum type) {
  return entry::query<GLuint>("glCreateShader", 0, [=](Context& c) -> GLuint {
    if (type != GL_VERTEX_SHADER && type != GL_FRAGMENT_SHADER) {
      c.invalid_enum("type", type);
      return 0;
    }
    return c.shader_objects.create_shader(type);
  });
}

void glShaderSource(GLuint shader, GLsizei count, const GLchar* const* string,
                    const GLint* length) {
  entry::immediate("glShaderSource", [=](Context& c) {
    gl::ShaderObject* s = gl::find_shader(c, shader);
    if (s == nullptr) return;
    if (count < 0) return c.error(GL_INVALID_VALUE, "count is negative");
    std::vector<std::string> sources;
    for (GLsizei i = 0; i < count; ++i) {
      const GLchar* text = string != nullptr ? string[i] : nullptr;
      if (text == nullptr) return c.error(GL_INVALID_VALUE, "a string is null");
      // A negative (or no) length: the string ends at its zero.
      if (length == nullptr || length[i] < 0)
        sources.emplace_back(text);
      else
        sources.emplace_back(text, static_cast<std::size_t>(length[i]));
    }
    s->sources = std::move(sources);
  });
}

void glCompileShader(GLuint shader) {
  entry::immediate("glCompileShader", [=](Context& c) {
    gl::ShaderObject* s = gl::find_shader(c, shader);
    if (s == nullptr) return;
    const gl::CompiledShader& r = c.shader_objects.compile(s->type, s->sources);
    s->log = r.log;
    s->compiled = r.shader != nullptr;
    if (r.shader) s->shader = r.shader;
  });
}

void glGetShaderiv(GLuint shader, GLenum pname, GLint* params) {
  entry::immediate("glGetShaderiv", [=](Context& c) {
    gl::ShaderObject* s = gl::find_shader(c, shader);
    if (s == nullptr) return;
    switch (pname) {
      case GL_SHADER_TYPE:
        *params = static_cast<GLint>(s->type);
        return;
      case GL_DELETE_STATUS:
        *params = s->delete_pending ? GL_TRUE : GL_FALSE;
        return;
      case GL_COMPILE_STATUS:
        *params = s->compiled ? GL_TRUE : GL_FALSE;
        return;
      case GL_INFO_LOG_LENGTH:
        *params = gl::text_length(s->log);
        return;
      case GL_SHADER_SOURCE_LENGTH: {
        std::string all;
        for (const std::string& t : s->sources) all += t;
        *params = gl::text_length(all);
        return;
      }
      default:
        return c.invalid_enum("pname", pname);
    }
  });
}

void glGetShaderInfoLog(GLuint shader, GLsizei bufSize, GLsizei* length, GLchar* infoLog) {
  entry::immediate("glGetShaderInfoLog", [=](Context& c) {
    if (gl::ShaderObject* s = gl::find_shader(c, shader))
      gl::copy_text(c, s->log, bufSize, length, infoLog);
  });
}

void glGetShaderSource(GLuint shader, GLsizei bufSize, GLsizei* length, GLchar* source) {
  entry::immediate("glGetShaderSource", [=](Context& c) {
    gl::ShaderObject* s = gl::find_shader(c, shader);
    if (s == nullptr) return;
    std::string all;
    for (const std::string& t : s->sources) all += t;
    gl::copy_text(c, all, bufSize, length, source);
  });
}

void glDeleteShader(GLuint shader) {
  entry::immediate("glDeleteShader", [=](Context& c) {
    if (shader == 0) return;
    gl::ShaderObject* s = gl::find_shader(c, shader);
    if (s == nullptr) return;
    s->delete_pending = true;
    gl::release(c, shader);
  });
}

GLboolean glIsShader(GLuint shader) {
  return entry::query<GLboolean>("glIsShader", GL_FALSE, [=](Context& c) -> GLboolean {
    return c.shader_objects.shader(shader) != nullptr ? GL_TRUE : GL_FALSE;
  });
}

GLuint glCreateProgram() {
  return entry::query<GLuint>(
      "glCreateProgram", 0, [](Context& c) -> GLuint { return c.shader_objects.create_program(); });
}

void glAttachShader(GLuint program, GLuint shader) {
  entry::immediate("glAttachShader", [=](Context& c) {
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return;
    gl::ShaderObject* s = gl::find_shader(c, shader);
    if (s == nullptr) return;
    if (std::find(p->attached.begin(), p->attached.end(), shader) != p->attached.end())
      return c.error(GL_INVALID_OPERATION, "the shader is attached already");
    p->attached.push_back(shader);
    ++s->attachments;
  });
}

void glDetachShader(GLuint program, GLuint shader) {
  entry::immediate("glDetachShader", [=](Context& c) {
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return;
    gl::ShaderObject* s = gl::find_shader(c, shader);
    if (s == nullptr) return;
    const auto it = std::find(p->attached.begin(), p->attached.end(), shader);
    if (it == p->attached.end()) return c.error(GL_INVALID_OPERATION, "the shader is not attached");
    p->attached.erase(it);
    --s->attachments;
    gl::release(c, shader);
  });
}

void glGetAttachedShaders(GLuint program, GLsizei maxCount, GLsizei* count, GLuint* shaders) {
  entry::immediate("glGetAttachedShaders", [=](Context& c) {
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return;
    if (maxCount < 0) return c.error(GL_INVALID_VALUE, "maxCount is negative");
    const auto n = std::min<std::size_t>(p->attached.size(), static_cast<std::size_t>(maxCount));
    std::copy_n(p->attached.begin(), n, shaders);
    if (count != nullptr) *count = static_cast<GLsizei>(n);
  });
}

void glBindAttribLocation(GLuint program, GLuint index, const GLchar* name) {
  entry::immediate("glBindAttribLocation", [=](Context& c) {
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return;
    if (index >= static_cast<GLuint>(facet::glsl::kMaxVertexAttribs))
      return c.error(GL_INVALID_VALUE, "index is not below GL_MAX_VERTEX_ATTRIBS");
    if (name == nullptr) return c.error(GL_INVALID_VALUE, "name is null");
    if (std::strncmp(name, "gl_", 3) == 0)
      return c.error(GL_INVALID_OPERATION, "names starting gl_ are GL's");
    p->bindings.attribute_locations[name] = static_cast<int>(index);
  });
}

void glBindFragDataLocation(GLuint program, GLuint color, const GLchar* name) {
  entry::immediate("glBindFragDataLocation", [=](Context& c) {
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return;
    if (color >= static_cast<GLuint>(facet::glsl::kMaxDrawBuffers))
      return c.error(GL_INVALID_VALUE, "color is not below GL_MAX_DRAW_BUFFERS");
    if (name == nullptr) return c.error(GL_INVALID_VALUE, "name is null");
    if (std::strncmp(name, "gl_", 3) == 0)
      return c.error(GL_INVALID_OPERATION, "names starting gl_ are GL's");
    p->bindings.fragment_data_locations[name] = static_cast<int>(color);
  });
}

void glLinkProgram(GLuint program) {
  entry::immediate("glLinkProgram", [=](Context& c) {
    if (gl::ProgramObject* p = gl::find_program(c, program)) gl::link(c, *p);
  });
}

void glValidateProgram(GLuint program) {
  entry::immediate("glValidateProgram", [=](Context& c) {
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return;
    p->validated = p->linked;
    if (!p->linked) p->log += "error: the program is not linked\n";
  });
}

void glGetProgramiv(GLuint program, GLenum pname, GLint* params) {
  entry::immediate("glGetProgramiv", [=](Context& c) {
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return;
    const facet::glsl::Program* linked = p->linked ? p->program.get() : nullptr;
    switch (pname) {
      case GL_DELETE_STATUS:
        *params = p->delete_pending ? GL_TRUE : GL_FALSE;
        return;
      case GL_LINK_STATUS:
        *params = p->linked ? GL_TRUE : GL_FALSE;
        return;
      case GL_VALIDATE_STATUS:
        *params = p->validated ? GL_TRUE : GL_FALSE;
        return;
      case GL_INFO_LOG_LENGTH:
        *params = gl::text_length(p->log);
        return;
      case GL_ATTACHED_SHADERS:
        *params = static_cast<GLint>(p->attached.size());
        return;
      case GL_ACTIVE_UNIFORMS:
        *params = linked != nullptr ? static_cast<GLint>(linked->uniforms().size()) : 0;
        return;
      case GL_ACTIVE_UNIFORM_MAX_LENGTH: {
        std::size_t n = 0;
        if (linked != nullptr)
          for (const auto& u : linked->uniforms())
            n = std::max(n, u.variable.name.size() + 1 + (u.variable.array_size > 0 ? 3 : 0));
        *params = static_cast<GLint>(n);
        return;
      }
      case GL_ACTIVE_ATTRIBUTES:
        *params = linked != nullptr ? static_cast<GLint>(linked->attributes().size()) : 0;
        return;
      case GL_ACTIVE_ATTRIBUTE_MAX_LENGTH: {
        std::size_t n = 0;
        if (linked != nullptr)
          for (const auto& a : linked->attributes()) n = std::max(n, a.variable.name.size() + 1);
        *params = static_cast<GLint>(n);
        return;
      }
      default:
        return c.invalid_enum("pname", pname);
    }
  });
}

void glGetProgramInfoLog(GLuint program, GLsizei bufSize, GLsizei* length, GLchar* infoLog) {
  entry::immediate("glGetProgramInfoLog", [=](Context& c) {
    if (gl::ProgramObject* p = gl::find_program(c, program))
      gl::copy_text(c, p->log, bufSize, length, infoLog);
  });
}

void glUseProgram(GLuint program) {
  entry::command("glUseProgram", [=](Context& c) {
    if (program != 0) {
      gl::ProgramObject* p = gl::find_program(c, program);
      if (p == nullptr) return;
      if (!p->linked) return c.error(GL_INVALID_OPERATION, "the program is not linked");
    }
    const GLuint previous = c.current_program;
    c.current_program = program;
    if (gl::ProgramObject* old = c.shader_objects.program(previous);
        old != nullptr && old->delete_pending && previous != program)
      gl::delete_program(c, previous);
  });
}

void glDeleteProgram(GLuint program) {
  entry::immediate("glDeleteProgram", [=](Context& c) {
    if (program == 0) return;
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return;
    p->delete_pending = true;
    if (c.current_program != program) gl::delete_program(c, program);
  });
}

GLboolean glIsProgram(GLuint program) {
  return entry::query<GLboolean>("glIsProgram", GL_FALSE, [=](Context& c) -> GLboolean {
    return c.shader_objects.program(program) != nullptr ? GL_TRUE : GL_FALSE;
  });
}

GLint glGetAttribLocation(GLuint program, const GLchar* name) {
  return entry::query<GLint>("glGetAttribLocation", -1, [=](Context& c) -> GLint {
    gl::ProgramObject* p = gl::find_program(c, program);
    if (p == nullptr) return -1;
    if (!p->linked) {
      c.error(GL_INVALID_OPERATION, "the program is not linked");
      return -1;
    }
    return name != nullptr ? p->program->attribute_location(name) : -1;
  });
}

}  // extern "C"
