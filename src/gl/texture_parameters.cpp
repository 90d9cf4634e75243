// Texture parameters (GL 1.5 §3.8.4, §6.1.3): glTexParameter and glGetTexParameter on the object
// bound to a target of the active unit, and the checks sampler objects share. A value the parameter
// cannot take is GL_INVALID_ENUM (an enum) or GL_INVALID_VALUE (a number), and changes nothing.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "enums.hpp"
#include "texture_parameters.hpp"

namespace facet::gl {

namespace {

bool min_filter_ok(GLenum f) {
  switch (f) {
    case GL_NEAREST:
    case GL_LINEAR:
    case GL_NEAREST_MIPMAP_NEAREST:
    case GL_LINEAR_MIPMAP_NEAREST:
    case GL_NEAREST_MIPMAP_LINEAR:
    case GL_LINEAR_MIPMAP_LINEAR:
      return true;
    default:
      return false;
  }
}

bool wrap_ok(GLenum w) {
  return w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_CLAMP_TO_BORDER || w == GL_REPEAT ||
         w == GL_MIRRORED_REPEAT;
}

// The bound object of `target` on the active unit, or null after the error.
TextureObject* parameter_object(Context& c, GLenum target) {
  const auto t = target_index(target);
  if (!t) {
    c.invalid_enum("target", target);
    return nullptr;
  }
  return c.bound_texture(*t);
}

}  // namespace

bool set_parameter(Context& c, TextureParameters& p, GLenum pname, const std::array<float, 4>& v,
                   bool sampler) {
  const auto e = static_cast<GLenum>(v[0]);
  const auto refuse = [&] { return c.invalid_enum("pname", pname), false; };
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (!min_filter_ok(e)) return c.invalid_enum("minification filter", e), false;
      p.min_filter = e;
      return true;
    case GL_TEXTURE_MAG_FILTER:
      if (e != GL_NEAREST && e != GL_LINEAR)
        return c.invalid_enum("magnification filter", e), false;
      p.mag_filter = e;
      return true;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
    case GL_TEXTURE_WRAP_R:
      if (!wrap_ok(e)) return c.invalid_enum("wrap mode", e), false;
      (pname == GL_TEXTURE_WRAP_S   ? p.wrap_s
       : pname == GL_TEXTURE_WRAP_T ? p.wrap_t
                                    : p.wrap_r) = e;
      return true;
    case GL_TEXTURE_BORDER_COLOR:
      p.border_color = {v[0], v[1], v[2], v[3]};
      return true;
    case GL_TEXTURE_MIN_LOD:
      p.min_lod = v[0];
      return true;
    case GL_TEXTURE_MAX_LOD:
      p.max_lod = v[0];
      return true;
    case GL_TEXTURE_LOD_BIAS:
      p.lod_bias = v[0];
      return true;
    case GL_TEXTURE_COMPARE_MODE:
      if (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE)
        return c.invalid_enum("compare mode", e), false;
      p.compare_mode = e;
      return true;
    case GL_TEXTURE_COMPARE_FUNC:
      if (!compare_func(e)) return c.invalid_enum("compare function", e), false;
      p.compare_func = e;
      return true;
    default:
      break;
  }
  // The texture object's own (a sampler object has none of them).
  if (sampler) return refuse();
  switch (pname) {
    case GL_TEXTURE_PRIORITY:
      p.priority = std::clamp(v[0], 0.0f, 1.0f);
      return true;
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL:
      if (v[0] < 0) return c.error(GL_INVALID_VALUE, "a level is negative"), false;
      (pname == GL_TEXTURE_BASE_LEVEL ? p.base_level : p.max_level) = static_cast<GLint>(v[0]);
      return true;
    case GL_GENERATE_MIPMAP:
      p.generate_mipmap = v[0] != 0;
      return true;
    case GL_DEPTH_TEXTURE_MODE:
      if (e != GL_LUMINANCE && e != GL_INTENSITY && e != GL_ALPHA)
        return c.invalid_enum("depth texture mode", e), false;
      p.depth_mode = e;
      return true;
    default:
      return refuse();
  }
}

std::vector<float> get_parameter(Context& c, const TextureParameters& p, GLenum pname,
                                 bool sampler) {
  const auto f = [](auto x) { return static_cast<float>(x); };
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      return {f(p.min_filter)};
    case GL_TEXTURE_MAG_FILTER:
      return {f(p.mag_filter)};
    case GL_TEXTURE_WRAP_S:
      return {f(p.wrap_s)};
    case GL_TEXTURE_WRAP_T:
      return {f(p.wrap_t)};
    case GL_TEXTURE_WRAP_R:
      return {f(p.wrap_r)};
    case GL_TEXTURE_BORDER_COLOR:
      return {p.border_color.r, p.border_color.g, p.border_color.b, p.border_color.a};
    case GL_TEXTURE_MIN_LOD:
      return {p.min_lod};
    case GL_TEXTURE_MAX_LOD:
      return {p.max_lod};
    case GL_TEXTURE_LOD_BIAS:
      return {p.lod_bias};
    case GL_TEXTURE_COMPARE_MODE:
      return {f(p.compare_mode)};
    case GL_TEXTURE_COMPARE_FUNC:
      return {f(p.compare_func)};
    default:
      break;
  }
  if (!sampler) {
    switch (pname) {
      case GL_TEXTURE_PRIORITY:
        return {p.priority};
      case GL_TEXTURE_RESIDENT:
        return {1};
      case GL_TEXTURE_BASE_LEVEL:
        return {f(p.base_level)};
      case GL_TEXTURE_MAX_LEVEL:
        return {f(p.max_level)};
      case GL_GENERATE_MIPMAP:
        return {p.generate_mipmap ? 1.0f : 0.0f};
      case GL_DEPTH_TEXTURE_MODE:
        return {f(p.depth_mode)};
      default:
        break;
    }
  }
  c.invalid_enum("pname", pname);
  return {};
}

namespace {

// glTexParameter with the values as floats (the integer forms convert exactly; enums are
// their values).
void tex_parameter(Context& c, GLenum target, GLenum pname, const std::array<float, 4>& v) {
  TextureObject* object = parameter_object(c, target);
  if (object == nullptr) return;
  if (set_parameter(c, object->parameters, pname, v, false)) object->changed();
}

// glGetTexParameter's values (as many as the parameter has), or empty after the error.
std::vector<float> get_tex_parameter(Context& c, GLenum target, GLenum pname) {
  TextureObject* object = parameter_object(c, target);
  if (object == nullptr) return {};
  return get_parameter(c, object->parameters, pname, false);
}

}  // namespace

bool scalar_parameter(GLenum pname) {
  return pname != GL_TEXTURE_BORDER_COLOR;
}

std::array<float, 4> parameter_from_ints(GLenum pname, const GLint* params) {
  std::array<float, 4> v{};
  const int n = scalar_parameter(pname) ? 1 : 4;
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] = pname == GL_TEXTURE_BORDER_COLOR
                                         ? static_cast<float>((2.0 * params[i] + 1) / 4294967295.0)
                                         : static_cast<float>(params[i]);
  return v;
}

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

namespace {

void parameter(const char* name, GLenum target, GLenum pname, std::array<float, 4> v,
               bool is_scalar) {
  entry::command(name, [=](Context& c) {
    if (is_scalar && !gl::scalar_parameter(pname)) return c.invalid_enum("pname", pname);
    gl::tex_parameter(c, target, pname, v);
  });
}

}  // namespace

extern "C" {

void glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  parameter("glTexParameterf", target, pname, {param, 0, 0, 0}, true);
}

void glTexParameteri(GLenum target, GLenum pname, GLint param) {
  parameter("glTexParameteri", target, pname, {static_cast<float>(param), 0, 0, 0}, true);
}

void glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  std::array<float, 4> v{};
  std::copy(params, params + (gl::scalar_parameter(pname) ? 1 : 4), v.begin());
  parameter("glTexParameterfv", target, pname, v, false);
}

void glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  parameter("glTexParameteriv", target, pname, gl::parameter_from_ints(pname, params), false);
}

void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  entry::immediate("glGetTexParameterfv", [=](Context& c) {
    entry::write_values(gl::get_tex_parameter(c, target, pname), params);
  });
}

void glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetTexParameteriv", [=](Context& c) {
    entry::write_values(gl::get_tex_parameter(c, target, pname), params,
                        pname == GL_TEXTURE_BORDER_COLOR);
  });
}

}  // extern "C"
