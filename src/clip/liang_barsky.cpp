// Liang–Barsky clipping with its p, q table.
#include "facet/clip/liang_barsky.hpp"

#include <algorithm>

namespace facet::clip {

ClippedSegment liang_barsky(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w, Trace* trace) {
  check_segment(p0, p1);
  const glm::dvec2 d = p1 - p0;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {p0.x - w.xmin, w.xmax - p0.x, p0.y - w.ymin, w.ymax - p0.y};
  static const char* const kEdge[4] = {"k = 1 (left)", "k = 2 (right)", "k = 3 (bottom)",
                                       "k = 4 (top)"};
  double u1 = 0, u2 = 1;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      // Parallel to this boundary: wholly outside it or no constraint.
      trace_step(trace, kEdge[k],
                 q[k] < 0 ? "p = 0 and q < 0: parallel and outside, reject"
                          : "p = 0: parallel to this boundary, no constraint",
                 {{"p", p[k]}, {"q", q[k]}});
      if (q[k] < 0) return std::nullopt;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0) {
      u1 = std::max(u1, r);  // entering this boundary's inside
    } else {
      u2 = std::min(u2, r);  // leaving it
    }
    trace_step(
        trace, kEdge[k],
        p[k] < 0 ? "p < 0: entering, u1 = max(u1, q/p)" : "p > 0: leaving, u2 = min(u2, q/p)",
        {{"p", p[k]}, {"q", q[k]}, {"q/p", r}, {"u1", u1}, {"u2", u2}});
    if (u1 > u2) {
      trace_step(trace, "reject", "u1 > u2: the segment misses the window");
      return std::nullopt;
    }
  }
  const Segment s{p0 + u1 * d, p0 + u2 * d};
  trace_step(trace, "accept", "visible from u1 to u2",
             {{"x0", s.p0.x}, {"y0", s.p0.y}, {"x1", s.p1.x}, {"y1", s.p1.y}});
  return s;
}

}  // namespace facet::clip
