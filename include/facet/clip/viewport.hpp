// Window-to-viewport mapping: world-coordinate windows onto device viewports, in 2D (with an
// aspect-preserving variant) and the 3D viewport mapping from normalized device coordinates to
// window coordinates and depth.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "facet/clip/clip_window.hpp"

namespace facet::clip {

// x_v = xv_min + (x_w − xw_min)·sx with sx = (xv_max − xv_min)/(xw_max − xw_min), likewise y:
// the 3×3 matrix T(viewport min)·S(sx, sy)·T(−window min).
glm::dmat3 window_to_viewport(const ClipWindow& window, const ClipWindow& viewport);

// The same with one scale, min(sx, sy), so shapes keep their proportions; the window's image is
// centred in the viewport.
glm::dmat3 window_to_viewport_uniform(const ClipWindow& window, const ClipWindow& viewport);

// glViewport/glDepthRange: NDC (x, y, z) ∈ [−1, 1]³ to window (x, y) in the viewport (origin
// bottom-left) and depth in [near, far] (default [0, 1]).
struct Viewport3d {
  double x = 0, y = 0, width = 1, height = 1;
  double depth_near = 0, depth_far = 1;
};
glm::dvec3 ndc_to_window(glm::dvec3 ndc, const Viewport3d& viewport) noexcept;

}  // namespace facet::clip
