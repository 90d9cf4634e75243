// GLUT's display mode (glutInitDisplayMode's bits) as the framebuffer a window's context gets
// (window_system.hpp): single or double buffered, with or without depth, stencil and
// accumulation buffers. Facet's GL is RGBA only, without stereo: a mode asking for colour
// index, luminance or stereo cannot be had.
#pragma once

#include "facet/gl/window_system.hpp"

namespace facet::glut {

// Whether a window of this mode can be made (glutGet(GLUT_DISPLAY_MODE_POSSIBLE)).
bool mode_possible(unsigned mode) noexcept;

// The framebuffer of a window of this mode (one that is possible): GLUT_DEPTH gives 24 bits,
// GLUT_STENCIL 8, GLUT_ACCUM 16 per component, as Mesa's visuals have them, GLUT_MULTISAMPLE
// at least `samples` samples a pixel (4 or 8; more than 8, one: no such framebuffer, as where
// GLX has no such visual); alpha is always kept (Facet's colour buffer is RGBA8).
FacetWindowConfig window_config(unsigned mode, int samples) noexcept;

// The sample counts a GLUT_MULTISAMPLE window can have (glutGetModeValues).
inline constexpr int kSampleCounts[] = {4, 8};

}  // namespace facet::glut
