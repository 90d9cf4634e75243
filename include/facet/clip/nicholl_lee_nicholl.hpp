// Nicholl–Lee–Nicholl line clipping: instead of chopping repeatedly, classify P1 as inside, in an
// edge region or in a corner region, and compare the direction of the segment with the rays
// from P1 through the window's corners to find at once which boundaries it enters and leaves by.
// The other regions are reduced to the left-edge and bottom-left-corner cases by reflections
// and a transposition of the plane, which map the window to a window.
#pragma once

#include "facet/clip/clip_window.hpp"
#include "facet/core/trace.hpp"

namespace facet::clip {

ClippedSegment nicholl_lee_nicholl(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w,
                                   Trace* trace = nullptr);

}  // namespace facet::clip
