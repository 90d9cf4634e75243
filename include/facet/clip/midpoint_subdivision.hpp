// Midpoint-subdivision line clipping: accept or reject a segment by its outcodes when that is
// trivial, otherwise split it at its midpoint and treat the halves alike — the algorithm of
// hardware that can add and shift but not divide. Subdivision stops when a piece is shorter than
// a tolerance (1e-13 of the segment's extent), so the endpoints found are that close to exact.
#pragma once

#include "facet/clip/clip_window.hpp"
#include "facet/core/trace.hpp"

namespace facet::clip {

ClippedSegment midpoint_subdivision(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w,
                                    Trace* trace = nullptr);

}  // namespace facet::clip
