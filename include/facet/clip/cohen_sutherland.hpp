// Cohen–Sutherland line clipping: 4-bit region codes, trivial accept when both are 0, trivial
// reject when they share a bit, otherwise chop at one boundary the outside end crosses and repeat.
#pragma once

#include <cstdint>

#include "facet/clip/clip_window.hpp"
#include "facet/core/trace.hpp"

namespace facet::clip {

// The textbook bit order, most significant first: above (ymax), below (ymin), right (xmax),
// left (xmin).
enum Outcode : std::uint8_t { kLeft = 1, kRight = 2, kBelow = 4, kAbove = 8 };

std::uint8_t outcode(glm::dvec2 p, const ClipWindow& w) noexcept;

ClippedSegment cohen_sutherland(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w,
                                Trace* trace = nullptr);

}  // namespace facet::clip
