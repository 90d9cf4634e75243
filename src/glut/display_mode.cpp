// GLUT's display modes (display_mode.hpp).
#include "facet/glut/display_mode.hpp"

#include <GL/freeglut.h>

#include <algorithm>

namespace facet::glut {

bool mode_possible(unsigned mode) noexcept {
  return (mode & (GLUT_INDEX | GLUT_LUMINANCE | GLUT_STEREO)) == 0;
}

FacetWindowConfig window_config(unsigned mode, int samples) noexcept {
  FacetWindowConfig c{};
  c.double_buffered = (mode & GLUT_DOUBLE) != 0 ? 1 : 0;
  c.depth_bits = (mode & GLUT_DEPTH) != 0 ? 24 : 0;
  c.stencil_bits = (mode & GLUT_STENCIL) != 0 ? 8 : 0;
  c.accum_bits = (mode & GLUT_ACCUM) != 0 ? 16 : 0;
  c.samples = (mode & GLUT_MULTISAMPLE) != 0 ? std::max(samples, 2) : 0;
  return c;
}

}  // namespace facet::glut
