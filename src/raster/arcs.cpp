// Parametric and DDA arcs, sectors, and filled circles and ellipses from their outlines.
#include "facet/raster/arcs.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "facet/core/error.hpp"
#include "facet/raster/midpoint_circle.hpp"
#include "facet/raster/midpoint_ellipse.hpp"

namespace facet::raster {
namespace {

void check_arc(glm::dvec2 c, double r, double a0, double a1) {
  for (double v : {c.x, c.y, r, a0, a1}) {
    if (!std::isfinite(v)) throw_invalid_argument("arc parameter", v, "must be finite");
  }
  if (!(r > 0) || r > (1 << 20)) throw_invalid_argument("radius", r, "must be in (0, 2^20]");
  if (!(a1 > a0) || a1 - a0 > 2 * std::numbers::pi + 1e-12) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("arc angles ", a0, " to ", a1, ": need a0 < a1 <= a0 + 2 pi"));
  }
}

std::vector<Span> spans_of(const std::vector<glm::ivec2>& outline) {
  std::map<int, std::pair<int, int>> rows;
  for (glm::ivec2 p : outline) {
    auto [it, fresh] = rows.try_emplace(p.y, p.x, p.x);
    if (!fresh) it->second = {std::min(it->second.first, p.x), std::max(it->second.second, p.x)};
  }
  std::vector<Span> spans;
  for (const auto& [y, xs] : rows) spans.push_back({y, xs.first, xs.second + 1});
  return spans;
}

}  // namespace

std::vector<glm::dvec2> parametric_arc(glm::dvec2 c, double r, double a0, double a1, int n) {
  check_arc(c, r, a0, a1);
  if (n < 1 || n > 1000000) throw_invalid_argument("segments", n, "must be in [1, 1000000]");
  std::vector<glm::dvec2> points;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    points.push_back(c + r * glm::dvec2(std::cos(a), std::sin(a)));
  }
  return points;
}

std::vector<glm::dvec2> sector_polygon(glm::dvec2 c, double r, double a0, double a1, int n) {
  std::vector<glm::dvec2> p = parametric_arc(c, r, a0, a1, n);
  p.insert(p.begin(), c);
  return p;
}

std::vector<glm::ivec2> dda_arc_pixels(glm::dvec2 c, double r, double a0, double a1, Trace* trace) {
  check_arc(c, r, a0, a1);
  double x = c.x + r * std::cos(a0), y = c.y + r * std::sin(a0);
  std::vector<glm::ivec2> pixels;
  auto plot = [&] {
    const glm::ivec2 p{static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
    if (pixels.empty() || pixels.back() != p) pixels.push_back(p);
  };
  plot();
  double turned = 0;
  while (turned < a1 - a0) {
    const double dtheta =
        std::min({0.01, 1 / (3.2 * (std::abs(x - c.x) + std::abs(y - c.y))), a1 - a0 - turned});
    x -= (y - c.y) * dtheta;
    y += (x - c.x) * dtheta;  // with the new x: the step is area-preserving and stays on the circle
    turned += dtheta;
    plot();
  }
  trace_step(
      trace, "dda arc",
      "x -= (y - y0) dtheta; y += (x - x0) dtheta, dtheta = min(0.01, 1/(3.2(|x-x0|+|y-y0|)))",
      {{"pixels", double(pixels.size())}});
  return pixels;
}

std::vector<Span> filled_circle_spans(int cx, int cy, int r) {
  return spans_of(circle_pixels(CircleAlgorithm::kMidpoint, cx, cy, r));
}

std::vector<Span> filled_ellipse_spans(int cx, int cy, int rx, int ry) {
  return spans_of(ellipse_pixels(cx, cy, rx, ry));
}

}  // namespace facet::raster
