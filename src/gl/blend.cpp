// Blending, the logic op and the alpha test's state (GL 1.5 §4.1.4, §4.1.8, §4.1.10).
#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "enums.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

namespace {

void blend_func(const char* name, GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha,
                GLenum dst_alpha) {
  entry::command(name, [=](Context& c) {
    if (!gl::blend_factor(src_rgb)) return c.invalid_enum("source factor", src_rgb);
    if (!gl::blend_factor(dst_rgb)) return c.invalid_enum("destination factor", dst_rgb);
    if (!gl::blend_factor(src_alpha)) return c.invalid_enum("source factor", src_alpha);
    if (!gl::blend_factor(dst_alpha)) return c.invalid_enum("destination factor", dst_alpha);
    c.color_buffer.blend_src_rgb = src_rgb;
    c.color_buffer.blend_dst_rgb = dst_rgb;
    c.color_buffer.blend_src_alpha = src_alpha;
    c.color_buffer.blend_dst_alpha = dst_alpha;
  });
}

void blend_equation(const char* name, GLenum rgb, GLenum alpha) {
  entry::command(name, [=](Context& c) {
    if (!gl::blend_equation(rgb)) return c.invalid_enum("equation", rgb);
    if (!gl::blend_equation(alpha)) return c.invalid_enum("equation", alpha);
    c.color_buffer.blend_equation_rgb = rgb;
    c.color_buffer.blend_equation_alpha = alpha;
  });
}

}  // namespace

extern "C" {

void glBlendFunc(GLenum sfactor, GLenum dfactor) {
  blend_func("glBlendFunc", sfactor, dfactor, sfactor, dfactor);
}

void glBlendFuncSeparate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha) {
  blend_func("glBlendFuncSeparate", src_rgb, dst_rgb, src_alpha, dst_alpha);
}

void glBlendEquation(GLenum mode) {
  blend_equation("glBlendEquation", mode, mode);
}

void glBlendEquationSeparate(GLenum rgb, GLenum alpha) {
  blend_equation("glBlendEquationSeparate", rgb, alpha);
}

void glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  const glm::vec4 color = glm::clamp(glm::vec4(r, g, b, a), 0.0f, 1.0f);
  entry::command("glBlendColor", [=](Context& c) { c.color_buffer.blend_color = color; });
}

void glLogicOp(GLenum opcode) {
  entry::command("glLogicOp", [=](Context& c) {
    if (!gl::logic_op(opcode)) return c.invalid_enum("opcode", opcode);
    c.color_buffer.logic_op_mode = opcode;
  });
}

void glAlphaFunc(GLenum func, GLclampf ref) {
  entry::command("glAlphaFunc", [=](Context& c) {
    if (!gl::compare_func(func)) return c.invalid_enum("func", func);
    c.color_buffer.alpha_func = func;
    c.color_buffer.alpha_ref = std::clamp(ref, 0.0f, 1.0f);
  });
}

}  // extern "C"
