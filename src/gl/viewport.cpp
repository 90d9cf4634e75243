// The viewport and the depth range (GL 1.5 §2.11.1) and the scissor rectangle (§4.1.2).
#include <algorithm>

#include <GL/gl.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  entry::command("glViewport", [=](Context& c) {
    if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE, "a size is negative");
    // Sizes are clamped to GL_MAX_VIEWPORT_DIMS.
    c.viewport.x = x;
    c.viewport.y = y;
    c.viewport.width = std::min(width, facet::gl::kMaxViewportDims);
    c.viewport.height = std::min(height, facet::gl::kMaxViewportDims);
  });
}

void glDepthRange(GLclampd near_val, GLclampd far_val) {
  entry::command("glDepthRange", [=](Context& c) {
    c.viewport.near = std::clamp(near_val, 0.0, 1.0);
    c.viewport.far = std::clamp(far_val, 0.0, 1.0);
  });
}

void glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  entry::command("glScissor", [=](Context& c) {
    if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE, "a size is negative");
    c.scissor.x = x;
    c.scissor.y = y;
    c.scissor.width = width;
    c.scissor.height = height;
  });
}

}  // extern "C"
