// The accumulation buffer (GL 1.5 §4.2.4): glAccum's five operations on the context's
// accumulation buffer (pipeline/accumulation_buffer.hpp, 16 bits per component as Mesa's), and
// glClearAccum's colour, which glClear(GL_ACCUM_BUFFER_BIT) clears it to.
#include <algorithm>

#include <GL/gl.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glAccum(GLenum op, GLfloat value) {
  entry::command("glAccum", [=](Context& c) {
    using facet::pipeline::AccumOp;
    AccumOp o;
    switch (op) {
      case GL_ACCUM:
        o = AccumOp::kAccum;
        break;
      case GL_LOAD:
        o = AccumOp::kLoad;
        break;
      case GL_ADD:
        o = AccumOp::kAdd;
        break;
      case GL_MULT:
        o = AccumOp::kMult;
        break;
      case GL_RETURN:
        o = AccumOp::kReturn;
        break;
      default:
        return c.invalid_enum("op", op);
    }
    facet::pipeline::AccumulationBuffer* acc = c.accumulation_buffer();
    if (c.draws_to_object() || c.reads_from_object())
      return c.error(GL_INVALID_OPERATION, "a framebuffer object has no accumulation buffer");
    if (acc == nullptr)
      return c.error(GL_INVALID_OPERATION, "the surface has no accumulation buffer");
    if (c.render_mode != GL_RENDER || !c.has_surface()) return;
    const auto apply = [&] { acc->apply(o, value, c.surface(), c.render_state()); };
    // RETURN writes the buffers glDrawBuffer names; ACCUM and LOAD read the one glReadBuffer
    // names.
    if (o == AccumOp::kReturn) return c.each_draw_buffer(apply);
    c.from_read_buffer(apply);
  });
}

void glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  entry::command("glClearAccum", [=](Context& c) {
    c.accum.clear = glm::clamp(glm::vec4(red, green, blue, alpha), -1.0f, 1.0f);
  });
}

}  // extern "C"
