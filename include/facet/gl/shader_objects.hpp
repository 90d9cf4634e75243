// Shader and program objects (GL 2.0 §2.15): the names glCreateShader and glCreateProgram give
// out (one name space for both, as Mesa has it), each shader's source, compiled form and info
// log, each program's attached shaders, bindings, linked form, info log and uniform values.
// Deleting an object in use only marks it: a shader goes when no program has it attached, a
// program when it is no longer current.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <GL/gl.h>

#include "facet/glsl/program.hpp"
#include "facet/glsl/shader.hpp"

namespace facet::gl {

struct ShaderObject {
  GLenum type = 0;  // GL_VERTEX_SHADER or GL_FRAGMENT_SHADER
  std::vector<std::string> sources;
  bool compiled = false;
  std::string log;
  std::shared_ptr<const glsl::Shader> shader;  // the last compile that succeeded
  bool delete_pending = false;
  int attachments = 0;
};

struct ProgramObject {
  std::vector<GLuint> attached;
  glsl::LinkOptions bindings;
  bool linked = false;
  bool validated = false;
  std::string log;
  std::shared_ptr<const glsl::Program> program;  // the last link that succeeded
  // The uniforms' values as each stage keeps them (its uniform slots).
  std::vector<std::uint32_t> vertex_uniforms, fragment_uniforms;
  bool delete_pending = false;
};

// What compiling a shader's sources gave: the shader where it compiled, and the log.
struct CompiledShader {
  std::shared_ptr<const glsl::Shader> shader;
  std::string log;
};

class ShaderObjects {
 public:
  GLuint create_shader(GLenum type);
  GLuint create_program();
  ShaderObject* shader(GLuint name);
  ProgramObject* program(GLuint name);
  bool exists(GLuint name) const { return shaders_.count(name) != 0 || programs_.count(name) != 0; }
  void remove_shader(GLuint name) { shaders_.erase(name); }
  void remove_program(GLuint name) { programs_.erase(name); }

  // Compiles `sources` as a shader of `type`, or gives back what compiling the same sources gave
  // before in this context; the same for links of the same compiled shaders with the same
  // bindings (a link that failed is made again). So a program that builds the same shaders again
  // — each frame, each window — gets the same code back, compiled once by glslang and the JIT.
  // At kCacheSize entries a cache starts again empty (what programs hold stays theirs).
  const CompiledShader& compile(GLenum type, const std::vector<std::string>& sources);
  glsl::LinkResult link(const std::shared_ptr<const glsl::Shader>& vertex,
                        const std::shared_ptr<const glsl::Shader>& fragment,
                        const glsl::LinkOptions& bindings);
  static constexpr std::size_t kCacheSize = 256;

 private:
  GLuint next_ = 1;
  std::map<GLuint, ShaderObject> shaders_;
  std::map<GLuint, ProgramObject> programs_;
  std::map<std::pair<GLenum, std::vector<std::string>>, CompiledShader> compiled_;
  using LinkKey = std::tuple<const glsl::Shader*, const glsl::Shader*, std::map<std::string, int>,
                             std::map<std::string, int>>;
  // Links that succeeded: their programs hold the shaders their keys name, alive.
  std::map<LinkKey, glsl::LinkResult> linked_;
};

}  // namespace facet::gl
