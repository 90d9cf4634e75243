// Sampler objects (GL 3.3 §3.8.2, ARB_sampler_objects): names, bindings to texture units, and
// their parameters, which replace the sampling state of the texture a unit samples (filters,
// wraps, border colour, levels of detail and bias, the depth comparison; the levels stay the
// texture's).
#include <algorithm>
#include <array>
#include <memory>
#include <type_traits>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "object_names.hpp"
#include "texture_parameters.hpp"

namespace facet::gl {

TextureParameters Context::sampling(int unit, const TextureObject& object) const {
  TextureParameters p = object.parameters;
  const GLuint name = sampler_bindings[static_cast<std::size_t>(unit)];
  if (name == 0) return p;
  const auto it = samplers.find(name);
  if (it == samplers.end() || it->second == nullptr) return p;
  const TextureParameters& s = *it->second;
  p.min_filter = s.min_filter;
  p.mag_filter = s.mag_filter;
  p.wrap_s = s.wrap_s;
  p.wrap_t = s.wrap_t;
  p.wrap_r = s.wrap_r;
  p.border_color = s.border_color;
  p.min_lod = s.min_lod;
  p.max_lod = s.max_lod;
  p.lod_bias = s.lod_bias;
  p.compare_mode = s.compare_mode;
  p.compare_func = s.compare_func;
  return p;
}

namespace {

// The sampler object `name` names, or null after GL_INVALID_OPERATION.
TextureParameters* sampler_object(Context& c, GLuint name) {
  const auto it = c.samplers.find(name);
  if (it == c.samplers.end() || it->second == nullptr) {
    c.error(GL_INVALID_OPERATION, "no sampler object has that name");
    return nullptr;
  }
  return it->second.get();
}

void parameter(const char* name, GLuint sampler, GLenum pname, std::array<float, 4> v,
               bool is_scalar) {
  entry::command(name, [=](Context& c) {
    if (is_scalar && !scalar_parameter(pname)) return c.invalid_enum("pname", pname);
    TextureParameters* p = sampler_object(c, sampler);
    if (p != nullptr) set_parameter(c, *p, pname, v, true);
  });
}

// glGetSamplerParameter's values as floats, integers, or integers with the border colour
// mapped to the integer range (`normalized`).
template <typename T>
void get(const char* name, GLuint sampler, GLenum pname, T* params, bool normalized = false) {
  entry::immediate(name, [=](Context& c) {
    const TextureParameters* p = sampler_object(c, sampler);
    if (p == nullptr) return;
    const std::vector<float> v = get_parameter(c, *p, pname, true);
    if constexpr (std::is_same_v<T, GLfloat>)
      entry::write_values(v, params);
    else if constexpr (std::is_same_v<T, GLint>)
      entry::write_values(v, params, normalized && pname == GL_TEXTURE_BORDER_COLOR);
    else
      for (std::size_t i = 0; i < v.size(); ++i)
        params[i] = static_cast<GLuint>(std::max(v[i], 0.0f));
  });
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glGenSamplers(GLsizei count, GLuint* samplers) {
  entry::immediate("glGenSamplers", [=](Context& c) {
    if (count < 0) return c.error(GL_INVALID_VALUE, "count is negative");
    // (A sampler object exists from its name's generation, GL 3.3 §3.8.2.)
    gl::generate_names(c.samplers, count, samplers,
                       [] { return std::make_shared<gl::TextureParameters>(); });
  });
}

void glDeleteSamplers(GLsizei count, const GLuint* samplers) {
  entry::immediate("glDeleteSamplers", [=](Context& c) {
    if (count < 0) return c.error(GL_INVALID_VALUE, "count is negative");
    for (GLsizei i = 0; i < count; ++i) {
      const GLuint name = samplers[i];
      if (name == 0 || c.samplers.erase(name) == 0) continue;
      // A deleted sampler that is bound leaves its units with none.
      for (GLuint& b : c.sampler_bindings)
        if (b == name) b = 0;
    }
  });
}

GLboolean glIsSampler(GLuint sampler) {
  return entry::query<GLboolean>("glIsSampler", GL_FALSE, [=](Context& c) -> GLboolean {
    return sampler != 0 && c.samplers.contains(sampler) ? GL_TRUE : GL_FALSE;
  });
}

void glBindSampler(GLuint unit, GLuint sampler) {
  entry::command("glBindSampler", [=](Context& c) {
    if (unit >= static_cast<GLuint>(gl::kMaxTextureUnits))
      return c.error(GL_INVALID_VALUE, "unit is past the texture units");
    if (sampler != 0 && !c.samplers.contains(sampler))
      return c.error(GL_INVALID_OPERATION, "no sampler object has that name");
    c.sampler_bindings[unit] = sampler;
  });
}

void glSamplerParameteri(GLuint sampler, GLenum pname, GLint param) {
  gl::parameter("glSamplerParameteri", sampler, pname, {static_cast<float>(param), 0, 0, 0}, true);
}

void glSamplerParameterf(GLuint sampler, GLenum pname, GLfloat param) {
  gl::parameter("glSamplerParameterf", sampler, pname, {param, 0, 0, 0}, true);
}

void glSamplerParameteriv(GLuint sampler, GLenum pname, const GLint* param) {
  gl::parameter("glSamplerParameteriv", sampler, pname, gl::parameter_from_ints(pname, param),
                false);
}

void glSamplerParameterfv(GLuint sampler, GLenum pname, const GLfloat* param) {
  std::array<float, 4> v{};
  std::copy(param, param + (gl::scalar_parameter(pname) ? 1 : 4), v.begin());
  gl::parameter("glSamplerParameterfv", sampler, pname, v, false);
}

void glSamplerParameterIiv(GLuint sampler, GLenum pname, const GLint* param) {
  // (The integer border colour of integer textures, which Facet has not: as the values given.)
  std::array<float, 4> v{};
  for (int i = 0; i < (gl::scalar_parameter(pname) ? 1 : 4); ++i)
    v[static_cast<std::size_t>(i)] = static_cast<float>(param[i]);
  gl::parameter("glSamplerParameterIiv", sampler, pname, v, false);
}

void glSamplerParameterIuiv(GLuint sampler, GLenum pname, const GLuint* param) {
  std::array<float, 4> v{};
  for (int i = 0; i < (gl::scalar_parameter(pname) ? 1 : 4); ++i)
    v[static_cast<std::size_t>(i)] = static_cast<float>(param[i]);
  gl::parameter("glSamplerParameterIuiv", sampler, pname, v, false);
}

void glGetSamplerParameteriv(GLuint sampler, GLenum pname, GLint* params) {
  gl::get("glGetSamplerParameteriv", sampler, pname, params, true);
}

void glGetSamplerParameterfv(GLuint sampler, GLenum pname, GLfloat* params) {
  gl::get("glGetSamplerParameterfv", sampler, pname, params);
}

void glGetSamplerParameterIiv(GLuint sampler, GLenum pname, GLint* params) {
  gl::get("glGetSamplerParameterIiv", sampler, pname, params);
}

void glGetSamplerParameterIuiv(GLuint sampler, GLenum pname, GLuint* params) {
  gl::get("glGetSamplerParameterIuiv", sampler, pname, params);
}

}  // extern "C"
