// Strokes — thick lines as filled polygons. A polyline of width w becomes the outline of the
// region within w/2 of it: its left side walked forward, a cap at the end, its right side walked
// back and a cap at the start (a closed polyline gets two rings instead of caps). Joins fill the
// gap on the outer side of each turn (miter up to a limit, round, or bevel); on the inner side the
// outline passes through the vertex, which the non-zero fill rule absorbs.
#pragma once

#include <span>

#include "facet/raster/path.hpp"

namespace facet::raster {

enum class LineCap { kButt, kRound, kSquare };
enum class LineJoin { kMiter, kRound, kBevel };

struct StrokeStyle {
  double width = 1;
  LineCap cap = LineCap::kButt;
  LineJoin join = LineJoin::kMiter;
  // A miter longer than miter_limit × width becomes a bevel (PostScript's rule; the miter length
  // of a turn with interior angle θ is width / sin(θ/2)).
  double miter_limit = 10;
  // The largest distance between a round cap or join and its flattened polygon, in pixels.
  double tolerance = 0.1;
};

// The outline to fill with FillRule::kNonZero. Repeated points are dropped; a single point draws
// a dot under round and square caps and nothing under butt caps. Throws kInvalidArgument for a
// width or miter limit that is not positive and finite, or non-finite points.
Path stroke(std::span<const glm::dvec2> points, bool closed, const StrokeStyle& style);

// The points of a circular arc of radius r about c from angle a0 to a1 (radians, either
// direction), with no more than `tolerance` between the arc and its chords.
void append_arc(Contour& out, glm::dvec2 c, double r, double a0, double a1, double tolerance);

}  // namespace facet::raster
