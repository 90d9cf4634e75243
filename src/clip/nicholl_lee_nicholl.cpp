// Nicholl–Lee–Nicholl: the region of P1, the corner rays, and at most two intersections.
#include "facet/clip/nicholl_lee_nicholl.hpp"

#include <algorithm>
#include <utility>

#include "facet/core/cross.hpp"

namespace facet::clip {
namespace {

// A symmetry of the plane that maps the window onto another axis-aligned window: optional
// transposition (x ↔ y), then optional negation of x and of y. It is exact in floating point.
struct Symmetry {
  bool swap = false, flip_x = false, flip_y = false;

  glm::dvec2 apply(glm::dvec2 p) const noexcept {
    if (swap) std::swap(p.x, p.y);
    if (flip_x) p.x = -p.x;
    if (flip_y) p.y = -p.y;
    return p;
  }
  glm::dvec2 undo(glm::dvec2 p) const noexcept {
    if (flip_y) p.y = -p.y;
    if (flip_x) p.x = -p.x;
    if (swap) std::swap(p.x, p.y);
    return p;
  }
  ClipWindow apply(const ClipWindow& w) const noexcept {
    ClipWindow r = swap ? ClipWindow{w.ymin, w.xmin, w.ymax, w.xmax} : w;
    if (flip_x) r = {-r.xmax, r.ymin, -r.xmin, r.ymax};
    if (flip_y) r = {r.xmin, -r.ymax, r.xmax, -r.ymin};
    return r;
  }
};

enum Edge { kLeftEdge, kRightEdge, kBottomEdge, kTopEdge };

// Parameter t along p + t·d where the line meets an edge's line.
double crossing(glm::dvec2 p, glm::dvec2 d, const ClipWindow& w, Edge e) noexcept {
  switch (e) {
    case kLeftEdge:
      return (w.xmin - p.x) / d.x;
    case kRightEdge:
      return (w.xmax - p.x) / d.x;
    case kBottomEdge:
      return (w.ymin - p.y) / d.y;
    case kTopEdge:
      break;
  }
  return (w.ymax - p.y) / d.y;
}

// Whether direction d lies in the sector swept counter-clockwise from ray u to ray v (< 180°).
bool in_sector(glm::dvec2 d, glm::dvec2 u, glm::dvec2 v) noexcept {
  return cross(u, d) >= 0 && cross(d, v) >= 0;
}

}  // namespace

ClippedSegment nicholl_lee_nicholl(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& window,
                                   Trace* trace) {
  check_segment(p0, p1);
  if (p0 == p1) {
    const bool in = window.contains(p0);
    trace_step(trace, in ? "accept" : "reject",
               "zero-length segment: visible iff its point is inside");
    return in ? ClippedSegment(Segment{p0, p1}) : std::nullopt;
  }
  // Reduce P1's region to inside, left edge or bottom-left corner.
  Symmetry s;
  const bool left = p0.x<window.xmin, right = p0.x> window.xmax;
  const bool below = p0.y<window.ymin, above = p0.y> window.ymax;
  const bool corner = (left || right) && (below || above);
  const char* region = "inside";
  if (corner) {
    s.flip_x = right;
    s.flip_y = above;
    region = "corner region: reduced to the bottom-left corner";
  } else if (left || right) {
    s.flip_x = right;
    region = "edge region: reduced to the left edge";
  } else if (below || above) {
    s.swap = true;  // below/above become left/right
    s.flip_x = above;
    region = "edge region: reduced to the left edge (axes swapped)";
  }
  const ClipWindow w = s.apply(window);
  const glm::dvec2 a = s.apply(p0), d = s.apply(p1) - a;
  trace_step(trace, "region", region, {{"x0", p0.x}, {"y0", p0.y}});

  const glm::dvec2 bl{w.xmin, w.ymin}, br{w.xmax, w.ymin}, tl{w.xmin, w.ymax}, tr{w.xmax, w.ymax};
  Edge enter{}, leave{};
  bool enters = true;  // false when P1 is inside
  if (!corner && !(left || right || below || above)) {
    enters = false;
    // Inside: the four corner rays cut the plane into the sectors of the four edges.
    if (in_sector(d, tr - a, tl - a))
      leave = kTopEdge;
    else if (in_sector(d, tl - a, bl - a))
      leave = kLeftEdge;
    else if (in_sector(d, bl - a, br - a))
      leave = kBottomEdge;
    else
      leave = kRightEdge;
  } else if (!corner) {
    // Left edge region: visible only between the rays to BL and TL; it enters by the left edge
    // and leaves by the bottom, right or top edge depending on the rays to BR and TR.
    if (!in_sector(d, bl - a, tl - a) || d.x <= 0) {
      trace_step(trace, "reject", "the direction is outside the rays to the left corners");
      return std::nullopt;
    }
    enter = kLeftEdge;
    leave = in_sector(d, bl - a, br - a)   ? kBottomEdge
            : in_sector(d, br - a, tr - a) ? kRightEdge
                                           : kTopEdge;
  } else {
    // Bottom-left corner region: visible between the rays to BR and TL; the ray to BL separates
    // entering by the bottom from entering by the left, the ray to TR leaving by the right from
    // leaving by the top.
    if (!in_sector(d, br - a, tl - a) || d.x <= 0 || d.y <= 0) {
      trace_step(trace, "reject", "the direction is outside the rays to BR and TL");
      return std::nullopt;
    }
    enter = cross(bl - a, d) >= 0 ? kLeftEdge : kBottomEdge;
    leave = cross(tr - a, d) >= 0 ? kTopEdge : kRightEdge;
  }
  static const char* const kNames[4] = {"left", "right", "bottom", "top"};
  const double t_in = enters ? crossing(a, d, w, enter) : 0.0;
  const double t_out = std::min(1.0, crossing(a, d, w, leave));
  if (trace) {
    trace_step(trace, "boundaries",
               std::string(enters ? "enters by the " : "starts inside; ") +
                   (enters ? kNames[enter] : "") + (enters ? " edge, " : "") + "leaves by the " +
                   kNames[leave] + " edge",
               {{"t_in", t_in}, {"t_out", t_out}});
  }
  if (t_in > 1 || t_in > t_out) {
    trace_step(trace, "reject", "the segment ends before it reaches the window");
    return std::nullopt;
  }
  const Segment out{s.undo(a + t_in * d), s.undo(a + t_out * d)};
  // The parametric points are computed in the reduced frame; mapping back is exact. Use the
  // original endpoints where the segment ends inside the window.
  return Segment{t_in == 0 ? p0 : out.p0, t_out == 1 ? p1 : out.p1};
}

}  // namespace facet::clip
