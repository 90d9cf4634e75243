// Colour-index state in an RGBA context (GL 1.5 §2.7, §4.2.2, §4.2.3): Facet's GL has only
// RGBA surfaces (colour-index mode is out of scope, docs/gl.md), where the current index, the
// clear index and the index write mask are state that programs may set and read back but that
// never reaches a pixel — as in any RGBA context.
#include <GL/gl.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

void set_index(const char* name, double i) {
  const auto v = static_cast<float>(i);
  entry::command(
      name, [=](Context& c) { c.current.index = v; }, entry::kInside);
}

}  // namespace

extern "C" {

void glIndexd(GLdouble c) {
  set_index("glIndexd", c);
}
void glIndexf(GLfloat c) {
  set_index("glIndexf", c);
}
void glIndexi(GLint c) {
  set_index("glIndexi", c);
}
void glIndexs(GLshort c) {
  set_index("glIndexs", c);
}
void glIndexub(GLubyte c) {
  set_index("glIndexub", c);
}
void glIndexdv(const GLdouble* c) {
  set_index("glIndexdv", c[0]);
}
void glIndexfv(const GLfloat* c) {
  set_index("glIndexfv", c[0]);
}
void glIndexiv(const GLint* c) {
  set_index("glIndexiv", c[0]);
}
void glIndexsv(const GLshort* c) {
  set_index("glIndexsv", c[0]);
}
void glIndexubv(const GLubyte* c) {
  set_index("glIndexubv", c[0]);
}

void glClearIndex(GLfloat c) {
  entry::command("glClearIndex", [=](Context& ctx) { ctx.color_buffer.clear_index = c; });
}

void glIndexMask(GLuint mask) {
  entry::command("glIndexMask", [=](Context& c) { c.color_buffer.index_mask = mask; });
}

}  // extern "C"
