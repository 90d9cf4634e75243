// glGetString (GL 1.5 §6.1.11): who made the implementation, which lanes it draws with, the
// version, and the extensions Facet's GL implements.
#include <GL/gl.h>

#include "entry.hpp"
#include "facet/core/lanes.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

const char* renderer_name() {
  if (facet::simd::avx512()) return "Facet (8 lanes, AVX-512)";
  if (facet::simd::avx2()) return "Facet (8 lanes, AVX2)";
  return "Facet (4 lanes, SSE)";
}

}  // namespace

extern "C" const GLubyte* glGetString(GLenum name) {
  return entry::query<const GLubyte*>("glGetString", nullptr, [=](Context& c) -> const GLubyte* {
    const char* s = nullptr;
    switch (name) {
      case GL_VENDOR:
        s = "Facet";
        break;
      case GL_RENDERER:
        s = renderer_name();
        break;
      case GL_VERSION:
        s = "1.5 Facet " FACET_VERSION;
        break;
      // Only those whose every enum and entry point is implemented.
      case GL_EXTENSIONS:
        s = "GL_EXT_stencil_wrap";
        break;
      default:
        c.invalid_enum("name", name);
        return nullptr;
    }
    return reinterpret_cast<const GLubyte*>(s);
  });
}
