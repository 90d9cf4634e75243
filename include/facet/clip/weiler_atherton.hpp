// Weiler–Atherton polygon clipping: the intersection of two arbitrary simple polygons — concave,
// with holes, giving several pieces — by inserting their crossings into both vertex lists and
// walking: along the subject from an entering crossing, along the clip polygon from a leaving
// one, until the walk closes.
//
// A polygon is a set of contours; holes are contours inside an odd number of others, and are
// oriented clockwise (outer contours counter-clockwise) on input, whatever their given order.
// Degenerate contacts — a vertex on the other polygon's edge, overlapping edges — are removed by
// shifting the clip polygon by a tiny amount (about 1e-10 of the polygons' size, the standard
// perturbation remedy), so results are exact to that tolerance.
#pragma once

#include <vector>

#include "facet/clip/sutherland_hodgman.hpp"
#include "facet/core/trace.hpp"

namespace facet::clip {

using Contours = std::vector<Polygon>;

// The intersection subject ∩ clip as contours (outer CCW, holes CW). Throws kInvalidArgument for
// non-finite coordinates or contours with fewer than 3 vertices.
Contours weiler_atherton(const Contours& subject, const Contours& clip, Trace* trace = nullptr);

// Even-odd membership in a set of contours, and the area they enclose (holes subtracted).
bool inside_contours(const Contours& contours, glm::dvec2 p) noexcept;
double contours_area(const Contours& contours) noexcept;

}  // namespace facet::clip
