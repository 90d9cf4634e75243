// How polygons are rasterized (GL 1.5 §3.5): culling and the front face, the polygon mode of
// each face, polygon offset.
#include <GL/gl.h>

#include "entry.hpp"
#include "enums.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glCullFace(GLenum mode) {
  entry::command("glCullFace", [=](Context& c) {
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK)
      return c.invalid_enum("mode", mode);
    c.polygon.cull_face = mode;
  });
}

void glFrontFace(GLenum mode) {
  entry::command("glFrontFace", [=](Context& c) {
    if (mode != GL_CW && mode != GL_CCW) return c.invalid_enum("mode", mode);
    c.polygon.front_face = mode;
  });
}

void glPolygonMode(GLenum face, GLenum mode) {
  entry::command("glPolygonMode", [=](Context& c) {
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
      return c.invalid_enum("face", face);
    if (!facet::gl::polygon_mode(mode)) return c.invalid_enum("mode", mode);
    if (face != GL_BACK) c.polygon.front_mode = mode;
    if (face != GL_FRONT) c.polygon.back_mode = mode;
  });
}

void glPolygonOffset(GLfloat factor, GLfloat units) {
  entry::command("glPolygonOffset", [=](Context& c) {
    c.polygon.offset_factor = factor;
    c.polygon.offset_units = units;
  });
}

}  // extern "C"
