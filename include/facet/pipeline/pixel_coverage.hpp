// The exact fraction of a pixel covered by a shape, for antialiased lines (a rectangle) and
// points (a disc).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "facet/clip/homogeneous_clip.hpp"

namespace facet::pipeline {

// The area of the convex quadrilateral q (either winding) inside the pixel [x, x+1] × [y, y+1]:
// the quadrilateral clipped to the pixel's four sides (by the pipeline's homogeneous clipper,
// with the pixel mapped to [−1, 1]²), then the shoelace formula.
inline double quad_pixel_coverage(const std::array<glm::dvec2, 4>& q, int x, int y) noexcept {
  clip::ClipPolygon<glm::dvec4, 12> poly, scratch;
  for (const glm::dvec2& p : q) poly.push({2 * (p.x - x) - 1, 2 * (p.y - y) - 1, 0, 1});
  const auto identity = [](const glm::dvec4& v) { return v; };
  const auto lerp = [](const glm::dvec4& a, const glm::dvec4& b, double t) {
    return a + (b - a) * t;
  };
  const int n = clip::clip_polygon(
      poly, scratch, clip::kClipLeft | clip::kClipRight | clip::kClipBottom | clip::kClipTop,
      identity, lerp);
  double twice_area = 0;
  for (int k = 0; k < n; ++k) {
    const glm::dvec4& a = poly.vertices[static_cast<std::size_t>(k)];
    const glm::dvec4& b = poly.vertices[static_cast<std::size_t>((k + 1) % n)];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return std::min(1.0, std::abs(twice_area) / 8);  // the pixel's side is 2 there: area / 4
}

namespace detail {

// ∫ √(r² − X²) dX from −r to x.
inline double disc_column_integral(double x, double r) noexcept {
  x = std::clamp(x, -r, r);
  return 0.5 * (x * std::sqrt(r * r - x * x) + r * r * std::asin(x / r)) +
         0.25 * std::numbers::pi * r * r;
}

// The area of the disc of radius r about the origin where X ≤ x and Y ≤ y. Each column X of
// the disc spans |Y| ≤ s(X) = √(r² − X²); the part below y has length clamp(y + s, 0, 2s),
// which is 2s where s ≤ y, y + s where s > |y|, and 0 where s ≤ −y; the columns where s = |y|
// lie at X = ±c, c = √(r² − y²).
inline double disc_quadrant_area(double x, double y, double r) noexcept {
  if (y <= -r || x <= -r) return 0;
  const auto I = [r](double v) { return disc_column_integral(v, r); };
  if (y >= r) return 2 * I(x);
  const double c = std::sqrt(r * r - y * y);
  const double xm = std::clamp(x, -c, c);
  const double middle = y * (xm + c) + I(xm) - I(-c);  // |X| < c: length y + s
  if (y < 0) return middle;
  return 2 * I(std::min(x, -c)) + middle + 2 * (I(std::max(x, c)) - I(c));
}

}  // namespace detail

// The area of the disc of radius r about `centre` inside the pixel [x, x+1] × [y, y+1].
inline double disc_pixel_coverage(glm::dvec2 centre, double r, int x, int y) noexcept {
  const double x0 = x - centre.x, y0 = y - centre.y, x1 = x0 + 1, y1 = y0 + 1;
  using detail::disc_quadrant_area;
  const double a = disc_quadrant_area(x1, y1, r) - disc_quadrant_area(x0, y1, r) -
                   disc_quadrant_area(x1, y0, r) + disc_quadrant_area(x0, y0, r);
  return std::clamp(a, 0.0, 1.0);
}

}  // namespace facet::pipeline
