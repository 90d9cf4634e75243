// glHint (GL 1.5 §5.6): recorded and reported; Facet renders the same for every hint.
#include <GL/gl.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" void glHint(GLenum target, GLenum mode) {
  entry::command("glHint", [=](Context& c) {
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)
      return c.invalid_enum("mode", mode);
    GLenum* hint = nullptr;
    switch (target) {
      case GL_PERSPECTIVE_CORRECTION_HINT:
        hint = &c.hints.perspective_correction;
        break;
      case GL_POINT_SMOOTH_HINT:
        hint = &c.hints.point_smooth;
        break;
      case GL_LINE_SMOOTH_HINT:
        hint = &c.hints.line_smooth;
        break;
      case GL_POLYGON_SMOOTH_HINT:
        hint = &c.hints.polygon_smooth;
        break;
      case GL_FOG_HINT:
        hint = &c.hints.fog;
        break;
      case GL_GENERATE_MIPMAP_HINT:
        hint = &c.hints.generate_mipmap;
        break;
      default:
        return c.invalid_enum("target", target);
    }
    *hint = mode;
  });
}
