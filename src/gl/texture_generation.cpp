// Texture coordinate generation (GL 1.5 §2.11.4): glTexGen and glGetTexGen for the active
// unit's s, t, r and q — the mode (object linear, eye linear, sphere map, reflection map,
// normal map) and the object and eye planes, an eye plane multiplied by the inverse of the
// modelview matrix of the call. The coordinates themselves are generated per vertex
// (fixed_function.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>
#include <glm/matrix.hpp>

#include "entry.hpp"

namespace facet::gl {

namespace {

// The index of s, t, r or q, or nullopt.
std::optional<std::size_t> coordinate(GLenum coord) {
  if (coord < GL_S || coord > GL_Q) return std::nullopt;
  return static_cast<std::size_t>(coord - GL_S);
}

void tex_gen(Context& c, GLenum coord, GLenum pname, const std::array<double, 4>& v) {
  const auto k = coordinate(coord);
  if (!k) return c.invalid_enum("coord", coord);
  TexGenState& g = c.texture.active_unit().gen[*k];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const auto mode = static_cast<GLenum>(v[0]);
      const bool ok = mode == GL_OBJECT_LINEAR || mode == GL_EYE_LINEAR ||
                      (mode == GL_SPHERE_MAP && *k < 2) ||
                      ((mode == GL_REFLECTION_MAP || mode == GL_NORMAL_MAP) && *k < 3);
      if (!ok) return c.invalid_enum("mode", mode);
      g.mode = mode;
      return;
    }
    case GL_OBJECT_PLANE:
      g.object_plane = glm::vec4(v[0], v[1], v[2], v[3]);
      return;
    case GL_EYE_PLANE:
      g.eye_plane = glm::vec4(v[0], v[1], v[2], v[3]) * glm::inverse(c.modelview());
      return;
    default:
      return c.invalid_enum("pname", pname);
  }
}

std::vector<double> get_tex_gen(Context& c, GLenum coord, GLenum pname) {
  const auto k = coordinate(coord);
  if (!k) {
    c.invalid_enum("coord", coord);
    return {};
  }
  const TexGenState& g = c.texture.active_unit().gen[*k];
  const auto plane = [](const glm::vec4& p) { return std::vector<double>{p.x, p.y, p.z, p.w}; };
  switch (pname) {
    case GL_TEXTURE_GEN_MODE:
      return {static_cast<double>(g.mode)};
    case GL_OBJECT_PLANE:
      return plane(g.object_plane);
    case GL_EYE_PLANE:
      return plane(g.eye_plane);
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

// The scalar forms take the mode alone.
void gen(const char* name, GLenum coord, GLenum pname, std::array<double, 4> v, bool is_scalar) {
  entry::command(name, [=](Context& c) {
    if (is_scalar && pname != GL_TEXTURE_GEN_MODE) return c.invalid_enum("pname", pname);
    gl::tex_gen(c, coord, pname, v);
  });
}

template <typename T>
std::array<double, 4> values(GLenum pname, const T* params) {
  std::array<double, 4> v{};
  std::copy(params, params + (pname == GL_TEXTURE_GEN_MODE ? 1 : 4), v.begin());
  return v;
}

template <typename T>
void get(const char* name, GLenum coord, GLenum pname, T* params) {
  entry::immediate(name, [=](Context& c) {
    const std::vector<double> v = gl::get_tex_gen(c, coord, pname);
    for (std::size_t i = 0; i < v.size(); ++i) params[i] = static_cast<T>(v[i]);
  });
}

}  // namespace

extern "C" {

void glTexGeni(GLenum coord, GLenum pname, GLint param) {
  gen("glTexGeni", coord, pname, {static_cast<double>(param)}, true);
}
void glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  gen("glTexGenf", coord, pname, {param}, true);
}
void glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  gen("glTexGend", coord, pname, {param}, true);
}
void glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  gen("glTexGeniv", coord, pname, values(pname, params), false);
}
void glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  gen("glTexGenfv", coord, pname, values(pname, params), false);
}
void glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  gen("glTexGendv", coord, pname, values(pname, params), false);
}
void glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  get("glGetTexGeniv", coord, pname, params);
}
void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  get("glGetTexGenfv", coord, pname, params);
}
void glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  get("glGetTexGendv", coord, pname, params);
}

}  // extern "C"
