// The axis-aligned clip window of 2D line and polygon clipping, and the segment type the line
// clippers return.
#pragma once

#include <optional>

#include <glm/vec2.hpp>

namespace facet::clip {

struct ClipWindow {
  double xmin = 0, ymin = 0, xmax = 1, ymax = 1;

  // Throws kInvalidArgument for a non-finite, empty or inverted window (xmin ≥ xmax or
  // ymin ≥ ymax), naming the values.
  static ClipWindow make(double xmin, double ymin, double xmax, double ymax);

  bool contains(glm::dvec2 p) const noexcept {
    return p.x >= xmin && p.x <= xmax && p.y >= ymin && p.y <= ymax;
  }
};

struct Segment {
  glm::dvec2 p0, p1;
};

// What a line clipper returns: the visible part of the segment, in the segment's own direction,
// or nothing when none of it is visible. A zero-length segment is visible iff its point is inside.
using ClippedSegment = std::optional<Segment>;

// Throws kInvalidArgument if a coordinate is not finite.
void check_segment(glm::dvec2 p0, glm::dvec2 p1);

}  // namespace facet::clip
