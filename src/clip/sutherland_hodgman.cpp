// The Sutherland–Hodgman edge-clipper pipeline.
#include "facet/clip/sutherland_hodgman.hpp"

#include <cmath>

#include "facet/core/cross.hpp"
#include "facet/core/error.hpp"

namespace facet::clip {
namespace {

// Removes repeated vertices and "spikes" (a vertex where the outline turns back on itself by
// 180°), which clipping a concave polygon leaves along the clip edges.
Polygon tidy(Polygon p) {
  bool changed = true;
  while (changed && !p.empty()) {
    changed = false;
    Polygon out;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!out.empty() && p[i] == out.back()) {
        changed = true;
        continue;
      }
      out.push_back(p[i]);
    }
    while (out.size() > 1 && out.front() == out.back()) out.pop_back(), changed = true;
    for (std::size_t i = 0; out.size() >= 3 && i < out.size(); ++i) {
      const glm::dvec2 a = out[(i + out.size() - 1) % out.size()], b = out[i],
                       c = out[(i + 1) % out.size()];
      const glm::dvec2 u = b - a, v = c - b;
      if (cross(u, v) == 0 && u.x * v.x + u.y * v.y < 0) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
    p = std::move(out);
  }
  if (p.size() < 3) p.clear();
  return p;
}

}  // namespace

double signed_area(std::span<const glm::dvec2> p) noexcept {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a;
}

Polygon sutherland_hodgman(std::span<const glm::dvec2> subject, const ConvexWindow& window,
                           Trace* trace) {
  for (glm::dvec2 v : subject) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      throw_invalid_argument("polygon vertex", str_cat("(", v.x, ", ", v.y, ")"), "must be finite");
    }
  }
  Polygon current(subject.begin(), subject.end());
  const auto& clip = window.vertices();
  for (std::size_t e = 0; e < clip.size() && !current.empty(); ++e) {
    const glm::dvec2 a = clip[e], edge = clip[(e + 1) % clip.size()] - a;
    // Signed distance (scaled) of a point from the edge's line; ≥ 0 is inside (left of a CCW edge).
    auto side = [&](glm::dvec2 p) { return cross(edge, p - a); };
    Polygon next;
    for (std::size_t i = 0; i < current.size(); ++i) {
      const glm::dvec2 s = current[(i + current.size() - 1) % current.size()], p = current[i];
      const double ds = side(s), dp = side(p);
      if (dp >= 0) {
        if (ds < 0) next.push_back(s + (p - s) * (ds / (ds - dp)));  // entering
        next.push_back(p);
      } else if (ds >= 0) {
        next.push_back(s + (p - s) * (ds / (ds - dp)));  // leaving
      }
    }
    current = std::move(next);
    if (trace) {
      std::string verts;
      for (glm::dvec2 v : current)
        verts += str_cat("(", format_number(v.x), ", ", format_number(v.y), ") ");
      trace_step(trace, str_cat("edge ", e + 1).c_str(),
                 str_cat("clip against (", format_number(a.x), ", ", format_number(a.y), ") - (",
                         format_number(a.x + edge.x), ", ", format_number(a.y + edge.y),
                         "): ", current.size(), " vertices ", verts));
    }
  }
  return tidy(std::move(current));
}

Polygon sutherland_hodgman(std::span<const glm::dvec2> subject, const ClipWindow& window,
                           Trace* trace) {
  return sutherland_hodgman(subject, ConvexWindow::from(window), trace);
}

}  // namespace facet::clip
