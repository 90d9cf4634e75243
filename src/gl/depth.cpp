// The depth buffer's state (GL 1.5 §4.1.5, §4.2.2, §4.2.3): the test's function, the write
// mask and the clear value.
#include <GL/gl.h>

#include "entry.hpp"
#include "enums.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glDepthFunc(GLenum func) {
  entry::command("glDepthFunc", [=](Context& c) {
    if (!facet::gl::compare_func(func)) return c.invalid_enum("func", func);
    c.depth.func = func;
  });
}

void glDepthMask(GLboolean flag) {
  entry::command("glDepthMask", [=](Context& c) { c.depth.write_mask = flag != GL_FALSE; });
}

void glClearDepth(GLclampd depth) {
  entry::command("glClearDepth", [=](Context& c) { c.depth.clear = std::clamp(depth, 0.0, 1.0); });
}

}  // extern "C"
