// Points' and lines' rasterization state (GL 1.5 §3.3, §3.4): size, width, line stipple.
#include <GL/gl.h>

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
