// The canvas primitives, built on the clipped Bresenham line and the scan-line filler.
#include "facet/raster/canvas.hpp"

#include <cmath>

#include "facet/core/error.hpp"
#include "facet/raster/arcs.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/midpoint_ellipse.hpp"
#include "facet/raster/wu_line.hpp"

namespace facet::raster {
namespace {

// The pixel containing p, in 64 bits so that far-away points stay exact enough to clip.
std::int64_t pixel_of(double v) {
  if (!std::isfinite(v) || std::abs(v) > 4e18)
    throw_invalid_argument("coordinate", v, "must be finite");
  return static_cast<std::int64_t>(std::floor(v));
}

void fill_spans(ImageView<Rgba8> image, const std::vector<Span>& spans, Rgba8 color) {
  for (const Span& s : spans) {
    if (s.y < 0 || s.y >= image.height()) continue;
    const int x0 = std::max(0, s.x_begin), x1 = std::min(image.width(), s.x_end);
    for (int x = x0; x < x1; ++x) image(x, s.y) = color;
  }
}

}  // namespace

void draw_line(ImageView<Rgba8> image, glm::dvec2 p0, glm::dvec2 p1, Rgba8 color) {
  const std::int64_t x0 = pixel_of(p0.x), y0 = pixel_of(p0.y), x1 = pixel_of(p1.x),
                     y1 = pixel_of(p1.y);
  // Beyond ±2^40 the decision parameters could overflow; such lines are clipped in floating
  // point to a box just larger than the canvas first (a difference below a pixel there).
  constexpr double kLimit = 1LL << 40;
  if (std::max({std::abs(double(x0)), std::abs(double(y0)), std::abs(double(x1)),
                std::abs(double(y1))}) > kLimit) {
    const double lo = -2.0 * (image.width() + image.height()), hi = -lo;
    double t0 = 0, t1 = 1;
    const glm::dvec2 d = p1 - p0;
    for (int axis = 0; axis < 2; ++axis) {
      for (double bound : {lo, hi}) {
        const double q = (bound == lo) ? p0[axis] - lo : hi - p0[axis];
        const double pk = (bound == lo) ? -d[axis] : d[axis];
        if (pk == 0) {
          if (q < 0) return;
          continue;
        }
        const double r = q / pk;
        if (pk < 0)
          t0 = std::max(t0, r);
        else
          t1 = std::min(t1, r);
      }
    }
    if (t0 > t1) return;
    draw_line(image, p0 + t0 * d, p0 + t1 * d, color);
    return;
  }
  bresenham_line_clipped(x0, y0, x1, y1, image.width(), image.height(),
                         [&](int x, int y) { image(x, y) = color; });
}

void draw_polyline(ImageView<Rgba8> image, std::span<const glm::dvec2> p, LineMode mode,
                   Rgba8 color) {
  switch (mode) {
    case LineMode::kLines:
      for (std::size_t i = 0; i + 1 < p.size(); i += 2) draw_line(image, p[i], p[i + 1], color);
      return;
    case LineMode::kLineStrip:
    case LineMode::kLineLoop:
      for (std::size_t i = 0; i + 1 < p.size(); ++i) draw_line(image, p[i], p[i + 1], color);
      if (mode == LineMode::kLineLoop && p.size() > 2) draw_line(image, p.back(), p.front(), color);
      return;
  }
}

void fill_polygon(ImageView<Rgba8> image, std::span<const glm::dvec2> polygon, FillRule rule,
                  Rgba8 color) {
  fill_polygon(polygon, rule, image.width(), image.height(), [&](const Span& s) {
    for (int x = s.x_begin; x < s.x_end; ++x) image(x, s.y) = color;
  });
}

void Canvas::blend(int x, int y, double f) noexcept {
  if (!target_.contains(x, y)) return;
  Rgba8& b = target_(x, y);
  auto mix = [f](std::uint8_t p, std::uint8_t q) {
    return static_cast<std::uint8_t>(std::lround(p * f + q * (1 - f)));
  };
  b = {mix(color_.r, b.r), mix(color_.g, b.g), mix(color_.b, b.b), mix(color_.a, b.a)};
}

void Canvas::line(glm::dvec2 p0, glm::dvec2 p1) {
  if (pattern_.solid() && !antialias_) {
    draw_line(target_, p0, p1, color_);
    return;
  }
  for (double v : {p0.x, p0.y, p1.x, p1.y}) {
    if (!std::isfinite(v) || std::abs(v) > (1 << 24)) {
      throw_invalid_argument("styled line coordinate", v, "must be finite and within 2^24");
    }
  }
  const bool steep = std::abs(p1.y - p0.y) > std::abs(p1.x - p0.x);
  if (antialias_) {
    // The pattern index is the column (or row) counted from the start point.
    const double start = std::floor(steep ? p0.y : p0.x);
    wu_line(p0.x, p0.y, p1.x, p1.y, [&](int x, int y, double f) {
      const auto k = static_cast<std::int64_t>(std::abs((steep ? y : x) - start));
      if (pattern_.on(phase_ + k)) blend(x, y, f);
    });
    phase_ += static_cast<std::int64_t>(std::abs(std::floor(steep ? p1.y : p1.x) - start));
    return;
  }
  const std::int64_t x0 = static_cast<std::int64_t>(std::floor(p0.x));
  const std::int64_t y0 = static_cast<std::int64_t>(std::floor(p0.y));
  const std::int64_t x1 = static_cast<std::int64_t>(std::floor(p1.x));
  const std::int64_t y1 = static_cast<std::int64_t>(std::floor(p1.y));
  const bool steep_i = std::abs(y1 - y0) > std::abs(x1 - x0);
  bresenham_line_clipped(x0, y0, x1, y1, target_.width(), target_.height(), [&](int x, int y) {
    const std::int64_t k = steep_i ? std::abs(y - y0) : std::abs(x - x0);
    if (pattern_.on(phase_ + k)) target_(x, y) = color_;
  });
  // The next segment starts at this one's last pixel, which keeps its pattern position.
  phase_ += std::max(std::abs(x1 - x0), std::abs(y1 - y0));
}

void Canvas::polyline(std::span<const glm::dvec2> p, LineMode mode) {
  switch (mode) {
    case LineMode::kLines:
      for (std::size_t i = 0; i + 1 < p.size(); i += 2) line(p[i], p[i + 1]);
      return;
    case LineMode::kLineStrip:
    case LineMode::kLineLoop:
      for (std::size_t i = 0; i + 1 < p.size(); ++i) line(p[i], p[i + 1]);
      if (mode == LineMode::kLineLoop && p.size() > 2) line(p.back(), p.front());
      return;
  }
}

void Canvas::move_to(glm::dvec2 p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw_invalid_argument("move_to", p.x + p.y, "must be finite");
  position_ = p;
}

void Canvas::line_to(glm::dvec2 p) {
  line(position_, p);
  position_ = p;
}

void Canvas::rect(glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 corners[4] = {a, {b.x, a.y}, b, {a.x, b.y}};
  polygon(corners, FillRule::kNonZero);
}

void Canvas::circle(glm::ivec2 c, int r, CircleAlgorithm algorithm) {
  if (r < 0 || r > (1 << 20)) throw_invalid_argument("radius", r, "must be in [0, 2^20]");
  raster::circle(algorithm, c.x, c.y, r, [&](int x, int y) { plot(x, y); });
}

void Canvas::filled_circle(glm::ivec2 c, int r) {
  if (r < 0 || r > (1 << 20)) throw_invalid_argument("radius", r, "must be in [0, 2^20]");
  fill_spans(target_, filled_circle_spans(c.x, c.y, r), color_);
}

void Canvas::ellipse(glm::ivec2 c, int rx, int ry) {
  if (rx < 0 || ry < 0 || rx > (1 << 20) || ry > (1 << 20)) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("ellipse radii ", rx, ", ", ry, ": must be in [0, 2^20]"));
  }
  midpoint_ellipse(c.x, c.y, rx, ry, [&](int x, int y) { plot(x, y); });
}

void Canvas::filled_ellipse(glm::ivec2 c, int rx, int ry) {
  fill_spans(target_, filled_ellipse_spans(c.x, c.y, rx, ry), color_);
}

void Canvas::arc(glm::dvec2 centre, double r, double a0, double a1, int n) {
  const std::vector<glm::dvec2> points = parametric_arc(centre, r, a0, a1, n);
  polyline(points, LineMode::kLineStrip);
}

}  // namespace facet::raster
