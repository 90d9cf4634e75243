// Sutherland–Hodgman polygon clipping: the subject polygon passes through a pipeline of edge
// clippers, one per edge of a convex clip polygon; each keeps the part on the inner side of its
// edge, emitting intersection points where the boundary is crossed.
//
// The subject may be concave; its clipped parts then stay joined by zero-area edges along the
// clip boundary (the algorithm's known property), which change neither the area nor which points
// are inside.
#pragma once

#include <span>
#include <vector>

#include "facet/clip/cyrus_beck.hpp"
#include "facet/core/trace.hpp"

namespace facet::clip {

using Polygon = std::vector<glm::dvec2>;

// The clipped polygon, empty when nothing is left; consecutive repeated vertices and vertices
// where the outline doubles straight back are removed. Throws kInvalidArgument for a
// non-finite subject vertex.
Polygon sutherland_hodgman(std::span<const glm::dvec2> subject, const ConvexWindow& window,
                           Trace* trace = nullptr);
Polygon sutherland_hodgman(std::span<const glm::dvec2> subject, const ClipWindow& window,
                           Trace* trace = nullptr);

// Twice the signed area (positive counter-clockwise), for tests and callers.
double signed_area(std::span<const glm::dvec2> polygon) noexcept;

}  // namespace facet::clip
