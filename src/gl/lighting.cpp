// Lighting state (GL 1.5 §2.14): the shade model.
#include <GL/gl.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" void glShadeModel(GLenum mode) {
  entry::command("glShadeModel", [=](Context& c) {
    if (mode != GL_FLAT && mode != GL_SMOOTH) return c.invalid_enum("mode", mode);
    c.lighting.shade_model = mode;
  });
}
