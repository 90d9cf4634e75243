// The texture environment (GL 1.5 §3.8.13): glTexEnv and glGetTexEnv for the active unit — the
// function (GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD or GL_COMBINE with its
// functions, sources, operands and scales), the environment colour — and
// GL_TEXTURE_FILTER_CONTROL's level-of-detail bias.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

namespace facet::gl {

namespace {

bool mode_ok(GLenum m) {
  return m == GL_MODULATE || m == GL_DECAL || m == GL_BLEND || m == GL_REPLACE || m == GL_ADD ||
         m == GL_COMBINE;
}

bool combine_ok(GLenum f, bool rgb) {
  switch (f) {
    case GL_REPLACE:
    case GL_MODULATE:
    case GL_ADD:
    case GL_ADD_SIGNED:
    case GL_INTERPOLATE:
    case GL_SUBTRACT:
      return true;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA:
      return rgb;
    default:
      return false;
  }
}

bool source_ok(GLenum s) {
  return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS ||
         (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + kMaxTextureUnits);
}

bool operand_ok(GLenum o, bool rgb) {
  if (o == GL_SRC_ALPHA || o == GL_ONE_MINUS_SRC_ALPHA) return true;
  return rgb && (o == GL_SRC_COLOR || o == GL_ONE_MINUS_SRC_COLOR);
}

void tex_env(Context& c, GLenum target, GLenum pname, const std::array<float, 4>& v) {
  TextureUnitState& u = c.texture.active_unit();
  const auto e = static_cast<GLenum>(v[0]);
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return c.invalid_enum("pname", pname);
    u.lod_bias = v[0];
    return;
  }
  if (target == GL_POINT_SPRITE) {
    if (pname != GL_COORD_REPLACE) return c.invalid_enum("pname", pname);
    u.coord_replace = v[0] != 0;
    return;
  }
  if (target != GL_TEXTURE_ENV) return c.invalid_enum("target", target);
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (!mode_ok(e)) return c.invalid_enum("texture function", e);
      u.env_mode = e;
      return;
    case GL_TEXTURE_ENV_COLOR:
      u.env_color = glm::clamp(glm::vec4(v[0], v[1], v[2], v[3]), 0.0f, 1.0f);
      return;
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA: {
      const bool rgb = pname == GL_COMBINE_RGB;
      if (!combine_ok(e, rgb)) return c.invalid_enum("combine function", e);
      (rgb ? u.combine_rgb : u.combine_alpha) = e;
      return;
    }
    case GL_SOURCE0_RGB:
    case GL_SOURCE1_RGB:
    case GL_SOURCE2_RGB:
    case GL_SOURCE0_ALPHA:
    case GL_SOURCE1_ALPHA:
    case GL_SOURCE2_ALPHA: {
      if (!source_ok(e)) return c.invalid_enum("combine source", e);
      const bool rgb = pname <= GL_SOURCE2_RGB;
      const auto k = static_cast<std::size_t>(pname - (rgb ? GL_SOURCE0_RGB : GL_SOURCE0_ALPHA));
      (rgb ? u.source_rgb : u.source_alpha)[k] = e;
      return;
    }
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB:
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA: {
      const bool rgb = pname <= GL_OPERAND2_RGB;
      if (!operand_ok(e, rgb)) return c.invalid_enum("combine operand", e);
      const auto k = static_cast<std::size_t>(pname - (rgb ? GL_OPERAND0_RGB : GL_OPERAND0_ALPHA));
      (rgb ? u.operand_rgb : u.operand_alpha)[k] = e;
      return;
    }
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      if (v[0] != 1 && v[0] != 2 && v[0] != 4)
        return c.error(GL_INVALID_VALUE, "the scale is not 1, 2 or 4");
      (pname == GL_RGB_SCALE ? u.rgb_scale : u.alpha_scale) = v[0];
      return;
    default:
      return c.invalid_enum("pname", pname);
  }
}

// glGetTexEnv's values, or empty after the error; `enum_valued` says the value is an enum.
std::vector<float> get_tex_env(Context& c, GLenum target, GLenum pname) {
  const TextureUnitState& u = c.texture.active_unit();
  const auto f = [](GLenum x) { return std::vector<float>{static_cast<float>(x)}; };
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname == GL_TEXTURE_LOD_BIAS) return {u.lod_bias};
    c.invalid_enum("pname", pname);
    return {};
  }
  if (target == GL_POINT_SPRITE) {
    if (pname == GL_COORD_REPLACE) return {u.coord_replace ? 1.0f : 0.0f};
    c.invalid_enum("pname", pname);
    return {};
  }
  if (target != GL_TEXTURE_ENV) {
    c.invalid_enum("target", target);
    return {};
  }
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      return f(u.env_mode);
    case GL_TEXTURE_ENV_COLOR:
      return {u.env_color.r, u.env_color.g, u.env_color.b, u.env_color.a};
    case GL_COMBINE_RGB:
      return f(u.combine_rgb);
    case GL_COMBINE_ALPHA:
      return f(u.combine_alpha);
    case GL_SOURCE0_RGB:
    case GL_SOURCE1_RGB:
    case GL_SOURCE2_RGB:
      return f(u.source_rgb[pname - GL_SOURCE0_RGB]);
    case GL_SOURCE0_ALPHA:
    case GL_SOURCE1_ALPHA:
    case GL_SOURCE2_ALPHA:
      return f(u.source_alpha[pname - GL_SOURCE0_ALPHA]);
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB:
      return f(u.operand_rgb[pname - GL_OPERAND0_RGB]);
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA:
      return f(u.operand_alpha[pname - GL_OPERAND0_ALPHA]);
    case GL_RGB_SCALE:
      return {u.rgb_scale};
    case GL_ALPHA_SCALE:
      return {u.alpha_scale};
    default:
      c.invalid_enum("pname", pname);
      return {};
  }
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

namespace {

void env(const char* name, GLenum target, GLenum pname, std::array<float, 4> v, bool is_scalar) {
  entry::command(name, [=](Context& c) {
    if (is_scalar && pname == GL_TEXTURE_ENV_COLOR) return c.invalid_enum("pname", pname);
    gl::tex_env(c, target, pname, v);
  });
}

}  // namespace

extern "C" {

void glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  env("glTexEnvf", target, pname, {param, 0, 0, 0}, true);
}

void glTexEnvi(GLenum target, GLenum pname, GLint param) {
  env("glTexEnvi", target, pname, {static_cast<float>(param), 0, 0, 0}, true);
}

void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  std::array<float, 4> v{};
  std::copy(params, params + (pname == GL_TEXTURE_ENV_COLOR ? 4 : 1), v.begin());
  env("glTexEnvfv", target, pname, v, false);
}

// An integer colour maps the integer range to [−1, 1] (GL 1.5 table 2.9).
void glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  std::array<float, 4> v{};
  if (pname == GL_TEXTURE_ENV_COLOR) {
    for (std::size_t i = 0; i < 4; ++i)
      v[i] = static_cast<float>((2.0 * params[i] + 1) / 4294967295.0);
  } else {
    v[0] = static_cast<float>(params[0]);
  }
  env("glTexEnviv", target, pname, v, false);
}

void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  entry::immediate("glGetTexEnvfv", [=](Context& c) {
    entry::write_values(gl::get_tex_env(c, target, pname), params);
  });
}

void glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetTexEnviv", [=](Context& c) {
    entry::write_values(gl::get_tex_env(c, target, pname), params, pname == GL_TEXTURE_ENV_COLOR);
  });
}

}  // extern "C"
