// Cyrus–Beck clipping and the validation of convex windows.
#include "facet/clip/cyrus_beck.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "facet/core/cross.hpp"
#include "facet/core/error.hpp"

namespace facet::clip {
namespace {

double dot(glm::dvec2 a, glm::dvec2 b) noexcept {
  return a.x * b.x + a.y * b.y;
}

}  // namespace

ConvexWindow::ConvexWindow(std::span<const glm::dvec2> in) {
  for (glm::dvec2 v : in) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      throw_invalid_argument("clip polygon vertex", str_cat("(", v.x, ", ", v.y, ")"),
                             "must be finite");
    }
  }
  // Drop repeated vertices, then collinear ones (including across the closing edge).
  std::vector<glm::dvec2> v;
  for (glm::dvec2 p : in) {
    if (v.empty() || p != v.back()) v.push_back(p);
  }
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  double area2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i) area2 += cross(v[i], v[(i + 1) % v.size()]);
  if (v.size() < 3 || area2 == 0) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("clip polygon: needs at least 3 distinct vertices enclosing an area (got ",
                        v.size(), ")"));
  }
  if (area2 < 0) std::ranges::reverse(v);
  for (bool changed = true; changed && v.size() >= 3;) {
    changed = false;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const glm::dvec2 a = v[(i + v.size() - 1) % v.size()], b = v[i], c = v[(i + 1) % v.size()];
      const double turn = cross(b - a, c - b);
      if (turn == 0) {
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
      if (turn < 0) {
        throw Error(ErrorKind::kInvalidArgument,
                    str_cat("clip polygon is not convex: it turns the other way at vertex (", b.x,
                            ", ", b.y, ")"));
      }
    }
  }
  // A polygon can turn left at every vertex and still wind round twice (a pentagram).
  double turning = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const glm::dvec2 e0 = v[(i + 1) % v.size()] - v[i];
    const glm::dvec2 e1 = v[(i + 2) % v.size()] - v[(i + 1) % v.size()];
    turning += std::atan2(cross(e0, e1), dot(e0, e1));
  }
  if (turning > 2 * std::numbers::pi + 1e-6) {
    throw Error(ErrorKind::kInvalidArgument, "clip polygon is not convex: it winds more than once");
  }
  vertices_ = std::move(v);
}

ConvexWindow ConvexWindow::from(const ClipWindow& w) {
  const glm::dvec2 corners[4] = {
      {w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
  return ConvexWindow(corners);
}

bool ConvexWindow::contains(glm::dvec2 p) const noexcept {
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const glm::dvec2 a = vertices_[i], b = vertices_[(i + 1) % vertices_.size()];
    if (cross(b - a, p - a) < 0) return false;
  }
  return true;
}

ClippedSegment cyrus_beck(glm::dvec2 p0, glm::dvec2 p1, const ConvexWindow& window, Trace* trace) {
  check_segment(p0, p1);
  const glm::dvec2 d = p1 - p0;
  const auto& v = window.vertices();
  double t_enter = 0, t_leave = 1;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const glm::dvec2 e = v[i], edge = v[(i + 1) % v.size()] - e;
    const glm::dvec2 n{-edge.y, edge.x};  // inward: the polygon is counter-clockwise
    const double num = dot(n, p0 - e);    // > 0 when P0 is inside this edge
    const double den = dot(n, d);
    if (den == 0) {
      trace_step(trace, "edge",
                 num < 0 ? "N.D = 0 and P0 outside: parallel and outside, reject"
                         : "N.D = 0: parallel to this edge, no constraint",
                 {{"edge", double(i)}, {"N.(P0-E)", num}});
      if (num < 0) return std::nullopt;
      continue;
    }
    const double t = -num / den;
    if (den > 0) {
      t_enter = std::max(t_enter, t);
    } else {
      t_leave = std::min(t_leave, t);
    }
    trace_step(trace, "edge",
               den > 0 ? "N.D > 0: entering, tE = max(tE, t)" : "N.D < 0: leaving, tL = min(tL, t)",
               {{"edge", double(i)},
                {"Nx", n.x},
                {"Ny", n.y},
                {"t", t},
                {"tE", t_enter},
                {"tL", t_leave}});
    if (t_enter > t_leave) {
      trace_step(trace, "reject", "tE > tL: the segment misses the window");
      return std::nullopt;
    }
  }
  const Segment s{p0 + t_enter * d, p0 + t_leave * d};
  trace_step(trace, "accept", "visible from tE to tL",
             {{"x0", s.p0.x}, {"y0", s.p0.y}, {"x1", s.p1.x}, {"y1", s.p1.y}});
  return s;
}

ClippedSegment cyrus_beck(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w, Trace* trace) {
  return cyrus_beck(p0, p1, ConvexWindow::from(w), trace);
}

}  // namespace facet::clip
