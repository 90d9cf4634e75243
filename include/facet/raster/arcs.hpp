// Arcs, sectors and filled circles and ellipses.
//
// The parametric arc of the slides samples p(θ) = c + r(cos θ, sin θ) at n + 1 equal steps and
// joins the points with lines. The "true curve" DDA arc of the exam guide turns the current point
// about the centre by a small Δθ = min(0.01, 1 / (3.2·(|x − x0| + |y − y0|))) each step —
// x −= (y − y0)Δθ, y += (x − x0)Δθ, using the new x — and plots the nearest pixel. Filled discs
// and ellipses fill each row between the outline's outermost pixels, so the fill and the outline
// agree.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "facet/core/trace.hpp"
#include "facet/raster/polygon_fill.hpp"

namespace facet::raster {

// Angles in radians, counter-clockwise from +x; the arc runs from a0 to a1 > a0 (at most one
// turn). Throws kInvalidArgument for r ≤ 0, n < 1 or a bad angle range.
std::vector<glm::dvec2> parametric_arc(glm::dvec2 centre, double r, double a0, double a1,
                                       int n = 30);
std::vector<glm::ivec2> dda_arc_pixels(glm::dvec2 centre, double r, double a0, double a1,
                                       Trace* trace = nullptr);
// The sector's outline: the centre followed by the arc's points.
std::vector<glm::dvec2> sector_polygon(glm::dvec2 centre, double r, double a0, double a1,
                                       int n = 30);

// Rows of the filled midpoint circle and ellipse (integer centre and radii ≥ 0).
std::vector<Span> filled_circle_spans(int cx, int cy, int r);
std::vector<Span> filled_ellipse_spans(int cx, int cy, int rx, int ry);

}  // namespace facet::raster
