// Cohen–Sutherland clipping. Chops are computed from the original segment's parametric form, so
// repeated chops do not accumulate rounding and every clipper of this module meets at the same
// points.
#include "facet/clip/cohen_sutherland.hpp"

#include <string>

namespace facet::clip {
namespace {

std::string code_text(std::uint8_t c) {
  std::string s;
  for (int bit = 3; bit >= 0; --bit) s += (c >> bit) & 1 ? '1' : '0';
  return s;
}

}  // namespace

std::uint8_t outcode(glm::dvec2 p, const ClipWindow& w) noexcept {
  std::uint8_t c = 0;
  if (p.y > w.ymax) c |= kAbove;
  if (p.y < w.ymin) c |= kBelow;
  if (p.x > w.xmax) c |= kRight;
  if (p.x < w.xmin) c |= kLeft;
  return c;
}

ClippedSegment cohen_sutherland(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w, Trace* trace) {
  check_segment(p0, p1);
  const glm::dvec2 a = p0, d = p1 - p0;  // the line a + t·d
  std::uint8_t c0 = outcode(p0, w), c1 = outcode(p1, w);
  // Each chop clears at least one bit of one code, so there are at most 4 rounds.
  for (int round = 0; round < 8; ++round) {
    if (trace) {
      trace_step(trace, "outcodes",
                 "code(P0) = " + code_text(c0) + ", code(P1) = " + code_text(c1) + " (bits ABRL)",
                 {{"x0", p0.x}, {"y0", p0.y}, {"x1", p1.x}, {"y1", p1.y}});
    }
    if ((c0 | c1) == 0) {
      trace_step(trace, "accept", "both codes are 0000: trivially accepted");
      return Segment{p0, p1};
    }
    if ((c0 & c1) != 0) {
      trace_step(trace, "reject", "code(P0) AND code(P1) != 0000: both ends outside one boundary");
      return std::nullopt;
    }
    // Chop the end that is outside at the first boundary its code names (above, below, right,
    // left in turn).
    const bool first = c0 != 0;
    const std::uint8_t c = first ? c0 : c1;
    double t;
    const char* edge;
    if (c & kAbove) {
      t = (w.ymax - a.y) / d.y, edge = "above: intersect y = ymax";
    } else if (c & kBelow) {
      t = (w.ymin - a.y) / d.y, edge = "below: intersect y = ymin";
    } else if (c & kRight) {
      t = (w.xmax - a.x) / d.x, edge = "right: intersect x = xmax";
    } else {
      t = (w.xmin - a.x) / d.x, edge = "left: intersect x = xmin";
    }
    glm::dvec2 q = a + t * d;
    // Snap the coordinate on the boundary exactly onto it.
    if (c & (kAbove | kBelow))
      q.y = (c & kAbove) ? w.ymax : w.ymin;
    else
      q.x = (c & kRight) ? w.xmax : w.xmin;
    if (first) {
      p0 = q;
      c0 = outcode(p0, w);
    } else {
      p1 = q;
      c1 = outcode(p1, w);
    }
    if (trace) {
      trace_step(trace, "chop", std::string(first ? "P0 " : "P1 ") + edge,
                 {{"t", t}, {"x", q.x}, {"y", q.y}});
    }
  }
  return std::nullopt;
}

}  // namespace facet::clip
