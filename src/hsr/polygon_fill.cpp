// Pixel coverage of convex polygons (polygon_fill.hpp).
#include "facet/hsr/polygon_fill.hpp"

namespace facet::hsr {
namespace {

bool less(const glm::dvec3& a, const glm::dvec3& b) noexcept {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

}  // namespace

bool covers(const ScreenPolygon& polygon, double px, double py) noexcept {
  const std::vector<glm::dvec3>& v = polygon.vertices;
  const std::size_t n = v.size();
  if (n < 3) return false;
  const double orientation = signed_area(polygon) > 0 ? 1 : -1;
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3 &a = v[k], &b = v[(k + 1) % n];
    if (a.x == b.x && a.y == b.y) continue;
    // The edge function from the smaller end, negated when the edge runs the other way: positive
    // inside a counter-clockwise polygon.
    const bool forward = less(a, b);
    const glm::dvec3& s = forward ? a : b;
    const glm::dvec3& e = forward ? b : a;
    double f = (e.x - s.x) * (py - s.y) - (e.y - s.y) * (px - s.x);
    if (!forward) f = -f;
    f *= orientation;
    if (f < 0) return false;
    if (f == 0) {
      // On the edge: kept on a left edge (running down, counter-clockwise) or a top edge
      // (horizontal, running left).
      const double dy = (b.y - a.y) * orientation, dx = (b.x - a.x) * orientation;
      const bool left = dy < 0, top = dy == 0 && dx < 0;
      if (!left && !top) return false;
    }
  }
  return true;
}

}  // namespace facet::hsr
