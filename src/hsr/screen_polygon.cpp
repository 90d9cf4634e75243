// Screen polygons and their shading planes (screen_polygon.hpp).
#include "facet/hsr/screen_polygon.hpp"

#include <algorithm>

namespace facet::hsr {

glm::dvec4 TriangleShade::color_at(double x, double y) const noexcept {
  const double w = inv_w.at(x, y);
  return {color_w[0].at(x, y) / w, color_w[1].at(x, y) / w, color_w[2].at(x, y) / w,
          color_w[3].at(x, y) / w};
}

std::optional<TriangleShade> shade_of(const ScreenTriangle& t) {
  const glm::dvec3 &p0 = t.window[0], &p1 = t.window[1], &p2 = t.window[2];
  const double area = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
  if (area == 0) return std::nullopt;
  // The plane through (x_k, y_k, f_k): f = a x + b y + c.
  const auto plane = [&](double f0, double f1, double f2) {
    Plane2 q;
    q.a = ((f1 - f0) * (p2.y - p0.y) - (f2 - f0) * (p1.y - p0.y)) / area;
    q.b = ((f2 - f0) * (p1.x - p0.x) - (f1 - f0) * (p2.x - p0.x)) / area;
    q.c = f0 - q.a * p0.x - q.b * p0.y;
    return q;
  };
  TriangleShade s;
  s.depth = plane(p0.z, p1.z, p2.z);
  s.inv_w = plane(t.inv_w[0], t.inv_w[1], t.inv_w[2]);
  for (int c = 0; c < 4; ++c) {
    s.color_w[static_cast<std::size_t>(c)] =
        plane(t.color[0][c] * t.inv_w[0], t.color[1][c] * t.inv_w[1], t.color[2][c] * t.inv_w[2]);
  }
  return s;
}

PolygonSet polygons_of(const HsrScene& scene) {
  PolygonSet out;
  for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
    const ScreenTriangle& t = scene.triangles[i];
    out.shades.push_back(shade_of(t));
    if (!out.shades.back()) continue;
    out.polygons.push_back(
        {{t.window[0], t.window[1], t.window[2]}, static_cast<std::uint32_t>(i)});
  }
  return out;
}

PolygonBounds bounds_of(const ScreenPolygon& p) noexcept {
  const glm::dvec3& f = p.vertices[0];
  PolygonBounds b{f.x, f.x, f.y, f.y, f.z, f.z};
  for (const glm::dvec3& v : p.vertices) {
    b.x0 = std::min(b.x0, v.x);
    b.x1 = std::max(b.x1, v.x);
    b.y0 = std::min(b.y0, v.y);
    b.y1 = std::max(b.y1, v.y);
    b.z0 = std::min(b.z0, v.z);
    b.z1 = std::max(b.z1, v.z);
  }
  return b;
}

double signed_area(const ScreenPolygon& p) noexcept {
  double twice = 0;
  for (std::size_t k = 0; k < p.vertices.size(); ++k) {
    const glm::dvec3 &a = p.vertices[k], &b = p.vertices[(k + 1) % p.vertices.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice;
}

}  // namespace facet::hsr
