// The raster position (GL 1.5 §2.13, GL 1.4's glWindowPos): glRasterPos transforms a point as
// a vertex is transformed and lit (Context::set_raster_position); glWindowPos sets window
// coordinates directly, with the current colour and texture coordinates as they are.
#include <algorithm>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

namespace facet::gl {

namespace {

void window_position(Context& c, float x, float y, float z) {
  RasterPosition& r = c.current.raster;
  const auto n = static_cast<float>(c.viewport.near), f = static_cast<float>(c.viewport.far);
  r.window = {x, y, n + std::clamp(z, 0.0f, 1.0f) * (f - n), 1};
  r.valid = true;
  r.color = glm::clamp(c.current.color, 0.0f, 1.0f);
  r.secondary_color = glm::clamp(c.current.secondary_color, 0.0f, 1.0f);
  r.tex_coords = c.current.tex_coords;
  r.distance = c.fog.coord_src == GL_FOG_COORD ? c.current.fog_coord : 0.0f;
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

void raster(const char* name, double x, double y, double z, double w) {
  const glm::vec4 p(x, y, z, w);
  entry::command(name, [=](Context& c) { c.set_raster_position(p); });
}

void window(const char* name, double x, double y, double z) {
  const auto fx = static_cast<float>(x), fy = static_cast<float>(y), fz = static_cast<float>(z);
  entry::command(name, [=](Context& c) { facet::gl::window_position(c, fx, fy, fz); });
}

}  // namespace

extern "C" {

// glRasterPos{234}{sifd}[v]
void glRasterPos2s(GLshort x, GLshort y) {
  raster("glRasterPos2s", x, y, 0, 1);
}
void glRasterPos2i(GLint x, GLint y) {
  raster("glRasterPos2i", x, y, 0, 1);
}
void glRasterPos2f(GLfloat x, GLfloat y) {
  raster("glRasterPos2f", x, y, 0, 1);
}
void glRasterPos2d(GLdouble x, GLdouble y) {
  raster("glRasterPos2d", x, y, 0, 1);
}
void glRasterPos3s(GLshort x, GLshort y, GLshort z) {
  raster("glRasterPos3s", x, y, z, 1);
}
void glRasterPos3i(GLint x, GLint y, GLint z) {
  raster("glRasterPos3i", x, y, z, 1);
}
void glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) {
  raster("glRasterPos3f", x, y, z, 1);
}
void glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) {
  raster("glRasterPos3d", x, y, z, 1);
}
void glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  raster("glRasterPos4s", x, y, z, w);
}
void glRasterPos4i(GLint x, GLint y, GLint z, GLint w) {
  raster("glRasterPos4i", x, y, z, w);
}
void glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  raster("glRasterPos4f", x, y, z, w);
}
void glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  raster("glRasterPos4d", x, y, z, w);
}
void glRasterPos2sv(const GLshort* v) {
  raster("glRasterPos2sv", v[0], v[1], 0, 1);
}
void glRasterPos2iv(const GLint* v) {
  raster("glRasterPos2iv", v[0], v[1], 0, 1);
}
void glRasterPos2fv(const GLfloat* v) {
  raster("glRasterPos2fv", v[0], v[1], 0, 1);
}
void glRasterPos2dv(const GLdouble* v) {
  raster("glRasterPos2dv", v[0], v[1], 0, 1);
}
void glRasterPos3sv(const GLshort* v) {
  raster("glRasterPos3sv", v[0], v[1], v[2], 1);
}
void glRasterPos3iv(const GLint* v) {
  raster("glRasterPos3iv", v[0], v[1], v[2], 1);
}
void glRasterPos3fv(const GLfloat* v) {
  raster("glRasterPos3fv", v[0], v[1], v[2], 1);
}
void glRasterPos3dv(const GLdouble* v) {
  raster("glRasterPos3dv", v[0], v[1], v[2], 1);
}
void glRasterPos4sv(const GLshort* v) {
  raster("glRasterPos4sv", v[0], v[1], v[2], v[3]);
}
void glRasterPos4iv(const GLint* v) {
  raster("glRasterPos4iv", v[0], v[1], v[2], v[3]);
}
void glRasterPos4fv(const GLfloat* v) {
  raster("glRasterPos4fv", v[0], v[1], v[2], v[3]);
}
void glRasterPos4dv(const GLdouble* v) {
  raster("glRasterPos4dv", v[0], v[1], v[2], v[3]);
}

// glWindowPos{23}{sifd}[v]
void glWindowPos2s(GLshort x, GLshort y) {
  window("glWindowPos2s", x, y, 0);
}
void glWindowPos2i(GLint x, GLint y) {
  window("glWindowPos2i", x, y, 0);
}
void glWindowPos2f(GLfloat x, GLfloat y) {
  window("glWindowPos2f", x, y, 0);
}
void glWindowPos2d(GLdouble x, GLdouble y) {
  window("glWindowPos2d", x, y, 0);
}
void glWindowPos3s(GLshort x, GLshort y, GLshort z) {
  window("glWindowPos3s", x, y, z);
}
void glWindowPos3i(GLint x, GLint y, GLint z) {
  window("glWindowPos3i", x, y, z);
}
void glWindowPos3f(GLfloat x, GLfloat y, GLfloat z) {
  window("glWindowPos3f", x, y, z);
}
void glWindowPos3d(GLdouble x, GLdouble y, GLdouble z) {
  window("glWindowPos3d", x, y, z);
}
void glWindowPos2sv(const GLshort* v) {
  window("glWindowPos2sv", v[0], v[1], 0);
}
void glWindowPos2iv(const GLint* v) {
  window("glWindowPos2iv", v[0], v[1], 0);
}
void glWindowPos2fv(const GLfloat* v) {
  window("glWindowPos2fv", v[0], v[1], 0);
}
void glWindowPos2dv(const GLdouble* v) {
  window("glWindowPos2dv", v[0], v[1], 0);
}
void glWindowPos3sv(const GLshort* v) {
  window("glWindowPos3sv", v[0], v[1], v[2]);
}
void glWindowPos3iv(const GLint* v) {
  window("glWindowPos3iv", v[0], v[1], v[2]);
}
void glWindowPos3fv(const GLfloat* v) {
  window("glWindowPos3fv", v[0], v[1], v[2]);
}
void glWindowPos3dv(const GLdouble* v) {
  window("glWindowPos3dv", v[0], v[1], v[2]);
}

}  // extern "C"
