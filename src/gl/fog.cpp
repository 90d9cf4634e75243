// Fog's state (GL 1.5 §3.10): glFog's mode, density, start and end, colour and the source of
// the fog coordinate. The fog itself is applied per fragment by fixed_function.cpp.
#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

void fog(const char* name, GLenum pname, std::array<float, 4> v, bool vector) {
  entry::command(name, [=](Context& c) {
    switch (pname) {
      case GL_FOG_MODE: {
        const auto mode = static_cast<GLenum>(v[0]);
        if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2)
          return c.invalid_enum("fog mode", mode);
        c.fog.mode = mode;
        return;
      }
      case GL_FOG_DENSITY:
        if (v[0] < 0) return c.error(GL_INVALID_VALUE, "the density is negative");
        c.fog.density = v[0];
        return;
      case GL_FOG_START:
        c.fog.start = v[0];
        return;
      case GL_FOG_END:
        c.fog.end = v[0];
        return;
      case GL_FOG_INDEX:
        return;  // colour-index mode: out of scope
      case GL_FOG_COORD_SRC: {
        const auto src = static_cast<GLenum>(v[0]);
        if (src != GL_FOG_COORD && src != GL_FRAGMENT_DEPTH)
          return c.invalid_enum("fog coordinate source", src);
        c.fog.coord_src = src;
        return;
      }
      case GL_FOG_COLOR:
        if (!vector) return c.invalid_enum("pname", pname);
        c.fog.color = glm::clamp(glm::vec4(v[0], v[1], v[2], v[3]), 0.0f, 1.0f);
        return;
      default:
        return c.invalid_enum("pname", pname);
    }
  });
}

}  // namespace

extern "C" {

void glFogf(GLenum pname, GLfloat param) {
  fog("glFogf", pname, {param}, false);
}
void glFogi(GLenum pname, GLint param) {
  fog("glFogi", pname, {static_cast<float>(param)}, false);
}
void glFogfv(GLenum pname, const GLfloat* p) {
  const int n = pname == GL_FOG_COLOR ? 4 : 1;
  std::array<float, 4> v{};
  for (int i = 0; i < n; ++i) v[i] = p[i];
  fog("glFogfv", pname, v, true);
}
void glFogiv(GLenum pname, const GLint* p) {
  // Colours map [−2³¹ + 1, 2³¹ − 1] onto [−1, 1]; the other values are taken as they are.
  const bool color = pname == GL_FOG_COLOR;
  std::array<float, 4> v{};
  for (int i = 0; i < (color ? 4 : 1); ++i)
    v[i] = color ? static_cast<float>(p[i] / 2147483647.0) : static_cast<float>(p[i]);
  fog("glFogiv", pname, v, true);
}

}  // extern "C"
