// Clipping of curves against a rectangular window: the parts of an axis-aligned ellipse (or a
// circle) inside it, as parameter intervals of p(t) = centre + (rx·cos t, ry·sin t), found from
// the curve's crossings with the window's four boundary lines.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "facet/clip/clip_window.hpp"

namespace facet::clip {

struct ArcInterval {
  double t0, t1;  // radians, t0 in [0, 2π), t0 < t1 ≤ t0 + 2π (counter-clockwise)
};

// Throws kInvalidArgument for a non-positive or non-finite radius or centre. The whole curve
// inside gives {0, 2π}; nothing inside gives no interval.
std::vector<ArcInterval> clip_ellipse(glm::dvec2 centre, double rx, double ry, const ClipWindow& w);
std::vector<ArcInterval> clip_circle(glm::dvec2 centre, double radius, const ClipWindow& w);

}  // namespace facet::clip
