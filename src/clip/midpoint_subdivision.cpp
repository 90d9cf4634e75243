// Midpoint subdivision with an explicit stack. Since the window is convex the visible pieces
// form one segment: the answer is the first and last visible parameter found.
#include "facet/clip/midpoint_subdivision.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "facet/clip/cohen_sutherland.hpp"

namespace facet::clip {

ClippedSegment midpoint_subdivision(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w,
                                    Trace* trace) {
  check_segment(p0, p1);
  const glm::dvec2 d = p1 - p0;
  // Pieces are parameter intervals [t0, t1] of p0 + t·d.
  struct Piece {
    double t0, t1;
  };
  const double min_length = 1e-13;  // in t: relative to the segment
  double first = 2, last = -1;      // visible parameter range found so far
  std::vector<Piece> stack{{0, 1}};
  int splits = 0;
  while (!stack.empty()) {
    const Piece piece = stack.back();
    stack.pop_back();
    const glm::dvec2 a = p0 + piece.t0 * d, b = p0 + piece.t1 * d;
    const std::uint8_t ca = outcode(a, w), cb = outcode(b, w);
    if ((ca | cb) == 0) {
      first = std::min(first, piece.t0);
      last = std::max(last, piece.t1);
      continue;
    }
    if ((ca & cb) != 0) continue;
    if (piece.t1 - piece.t0 <= min_length) {
      // Too short to split further: it is visible if either end is.
      if (ca == 0 || cb == 0) {
        const double t = ca == 0 ? piece.t0 : piece.t1;
        first = std::min(first, t);
        last = std::max(last, t);
      }
      continue;
    }
    // Pieces that can only extend the visible range are worth splitting.
    if (piece.t0 >= first && piece.t1 <= last) continue;
    const double tm = 0.5 * (piece.t0 + piece.t1);
    ++splits;
    stack.push_back({tm, piece.t1});
    stack.push_back({piece.t0, tm});
  }
  trace_step(trace, "subdivision",
             "pieces split at their midpoints until trivially accepted or rejected",
             {{"splits", double(splits)}});
  if (first > last) {
    trace_step(trace, "reject", "no piece is visible");
    return std::nullopt;
  }
  const Segment s{first == 0 ? p0 : p0 + first * d, last == 1 ? p1 : p0 + last * d};
  trace_step(trace, "accept", "the visible pieces join into one segment",
             {{"x0", s.p0.x}, {"y0", s.p0.y}, {"x1", s.p1.x}, {"y1", s.p1.y}});
  return s;
}

}  // namespace facet::clip
