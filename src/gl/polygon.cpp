// How polygons are rasterized (GL 1.5 §3.5): culling and the front face, the polygon mode of
// each face, polygon offset, the polygon stipple.
#include <vector>

#include <GL/gl.h>

#include "entry.hpp"
#include "enums.hpp"
#include "pixel_formats.hpp"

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

// The pattern is a 32 × 32 bitmap under the unpack modes, unpacked when the call is made.
void glPolygonStipple(const GLubyte* mask) {
  const Context* now = facet::gl::current_context();
  if (now == nullptr || mask == nullptr) return;
  const std::vector<bool> bits = facet::gl::unpack_bitmap(now->unpack, 32, 32, mask);
  facet::gl::PolygonStippleGroup pattern;
  for (int y = 0; y < 32; ++y) {
    std::uint32_t row = 0;
    for (int x = 0; x < 32; ++x)
      if (bits[static_cast<std::size_t>(y * 32 + x)]) row |= 1u << x;
    pattern.rows[static_cast<std::size_t>(y)] = row;
  }
  entry::command("glPolygonStipple", [=](Context& c) { c.polygon_stipple = pattern; });
}

void glGetPolygonStipple(GLubyte* mask) {
  entry::immediate("glGetPolygonStipple", [=](Context& c) {
    if (mask == nullptr) return;
    std::vector<bool> bits(32 * 32);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x)
        bits[static_cast<std::size_t>(y * 32 + x)] = c.polygon_stipple.passes(x, y);
    facet::gl::pack_bitmap(c.pack, 32, 32, bits, mask);
  });
}

}  // extern "C"
