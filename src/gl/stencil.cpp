// The stencil test's state, per face (GL 1.5 §4.1.5, GL 2.0's separate stencil): function,
// reference and mask, the operations, the write mask and the clear value.
#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "enums.hpp"

using facet::gl::Context;
using facet::gl::StencilFaceState;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

namespace {

bool face_ok(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

template <typename Set>
void each_face(Context& c, GLenum face, Set set) {
  if (face != GL_BACK) set(c.stencil.front);
  if (face != GL_FRONT) set(c.stencil.back);
}

void stencil_func(const char* name, GLenum face, GLenum func, GLint ref, GLuint mask) {
  entry::command(name, [=](Context& c) {
    if (!face_ok(face)) return c.invalid_enum("face", face);
    if (!gl::compare_func(func)) return c.invalid_enum("func", func);
    each_face(c, face, [&](StencilFaceState& s) {
      s.func = func;
      s.ref = ref;
      s.value_mask = mask;
    });
  });
}

void stencil_op(const char* name, GLenum face, GLenum fail, GLenum zfail, GLenum zpass) {
  entry::command(name, [=](Context& c) {
    if (!face_ok(face)) return c.invalid_enum("face", face);
    for (GLenum op : {fail, zfail, zpass})
      if (!gl::stencil_op(op)) return c.invalid_enum("operation", op);
    each_face(c, face, [&](StencilFaceState& s) {
      s.fail = fail;
      s.depth_fail = zfail;
      s.depth_pass = zpass;
    });
  });
}

void stencil_mask(const char* name, GLenum face, GLuint mask) {
  entry::command(name, [=](Context& c) {
    if (!face_ok(face)) return c.invalid_enum("face", face);
    each_face(c, face, [&](StencilFaceState& s) { s.write_mask = mask; });
  });
}

}  // namespace

extern "C" {

void glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  stencil_func("glStencilFunc", GL_FRONT_AND_BACK, func, ref, mask);
}
void glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask) {
  stencil_func("glStencilFuncSeparate", face, func, ref, mask);
}
void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  stencil_op("glStencilOp", GL_FRONT_AND_BACK, fail, zfail, zpass);
}
void glStencilOpSeparate(GLenum face, GLenum fail, GLenum zfail, GLenum zpass) {
  stencil_op("glStencilOpSeparate", face, fail, zfail, zpass);
}
void glStencilMask(GLuint mask) {
  stencil_mask("glStencilMask", GL_FRONT_AND_BACK, mask);
}
void glStencilMaskSeparate(GLenum face, GLuint mask) {
  stencil_mask("glStencilMaskSeparate", face, mask);
}
void glClearStencil(GLint s) {
  entry::command("glClearStencil", [=](Context& c) { c.stencil.clear = s; });
}

}  // extern "C"
