// Points' and lines' rasterization state (GL 1.5 §3.3, §3.4): size, width, line stipple, the
// point parameters.
#include <algorithm>
#include <array>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glPointSize(GLfloat size) {
  entry::command("glPointSize", [=](Context& c) {
    if (!(size > 0)) return c.error(GL_INVALID_VALUE, "size must be positive");
    c.point.size = size;
  });
}

void glLineWidth(GLfloat width) {
  entry::command("glLineWidth", [=](Context& c) {
    if (!(width > 0)) return c.error(GL_INVALID_VALUE, "width must be positive");
    c.line.width = width;
  });
}

void glLineStipple(GLint factor, GLushort pattern) {
  entry::command("glLineStipple", [=](Context& c) {
    c.line.stipple_factor = std::clamp(factor, 1, 256);
    c.line.stipple_pattern = pattern;
  });
}

}  // extern "C"

// GL 1.4's point parameters (GL 1.5 §3.3): the size range, the fade threshold and the distance
// attenuation's coefficients, kept and read back. (Facet draws every point of a draw at one size:
// the attenuation of sizes by eye distance is not applied yet; docs/gl.md.)
namespace {

void point_parameter(Context& c, GLenum pname, const GLfloat* v) {
  switch (pname) {
    case GL_POINT_SIZE_MIN:
    case GL_POINT_SIZE_MAX:
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (v[0] < 0) return c.error(GL_INVALID_VALUE, "the value is negative");
      (pname == GL_POINT_SIZE_MIN   ? c.point.size_min
       : pname == GL_POINT_SIZE_MAX ? c.point.size_max
                                    : c.point.fade_threshold) = v[0];
      return;
    case GL_POINT_DISTANCE_ATTENUATION:
      c.point.distance_attenuation = {v[0], v[1], v[2]};
      return;
    case GL_POINT_SPRITE_COORD_ORIGIN: {
      const auto origin = static_cast<GLenum>(v[0]);
      if (origin != GL_LOWER_LEFT && origin != GL_UPPER_LEFT)
        return c.error(GL_INVALID_VALUE, "the origin is not GL_LOWER_LEFT or GL_UPPER_LEFT");
      c.point.sprite_origin = origin;
      return;
    }
    default:
      return c.invalid_enum("pname", pname);
  }
}

void parameters(const char* name, GLenum pname, const GLfloat* v) {
  if (v == nullptr) return;
  const int n = pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1;
  std::array<GLfloat, 3> copy{};
  for (int i = 0; i < n; ++i) copy[static_cast<std::size_t>(i)] = v[i];
  entry::command(name, [=](Context& c) { point_parameter(c, pname, copy.data()); });
}

}  // namespace

extern "C" {

void glPointParameterf(GLenum pname, GLfloat param) {
  if (pname == GL_POINT_DISTANCE_ATTENUATION) {
    entry::command("glPointParameterf", [=](Context& c) { c.invalid_enum("pname", pname); });
    return;
  }
  parameters("glPointParameterf", pname, &param);
}
void glPointParameteri(GLenum pname, GLint param) {
  const auto v = static_cast<GLfloat>(param);
  if (pname == GL_POINT_DISTANCE_ATTENUATION) {
    entry::command("glPointParameteri", [=](Context& c) { c.invalid_enum("pname", pname); });
    return;
  }
  parameters("glPointParameteri", pname, &v);
}
void glPointParameterfv(GLenum pname, const GLfloat* params) {
  parameters("glPointParameterfv", pname, params);
}
void glPointParameteriv(GLenum pname, const GLint* params) {
  if (params == nullptr) return;
  const GLfloat v[3] = {
      static_cast<GLfloat>(params[0]),
      static_cast<GLfloat>(pname == GL_POINT_DISTANCE_ATTENUATION ? params[1] : 0),
      static_cast<GLfloat>(pname == GL_POINT_DISTANCE_ATTENUATION ? params[2] : 0)};
  parameters("glPointParameteriv", pname, v);
}

}  // extern "C"
