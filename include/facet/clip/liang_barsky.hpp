// Liang–Barsky line clipping: the segment P0 + u·(P1 − P0), u ∈ [0, 1], is inside boundary k when
// u·p_k ≤ q_k; the four inequalities narrow u to [u1, u2], without any recursion.
#pragma once

#include "facet/clip/clip_window.hpp"
#include "facet/core/trace.hpp"

namespace facet::clip {

// p = (−Δx, Δx, −Δy, Δy), q = (x0 − xmin, xmax − x0, y0 − ymin, ymax − y0).
ClippedSegment liang_barsky(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w,
                            Trace* trace = nullptr);

}  // namespace facet::clip
