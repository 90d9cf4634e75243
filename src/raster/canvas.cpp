// The canvas primitives, built on the clipped Bresenham line and the scan-line filler.
#include "facet/raster/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "facet/core/error.hpp"
#include "facet/raster/arcs.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/dash.hpp"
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

void Canvas::set_line_width(double width) {
  if (!std::isfinite(width) || width <= 0 || width > 1e6)
    throw_invalid_argument("line width", width, "must be in (0, 1e6]");
  stroke_.width = width;
}

void Canvas::set_miter_limit(double limit) {
  if (!std::isfinite(limit) || limit < 1)
    throw_invalid_argument("miter limit", limit, "must be at least 1");
  stroke_.miter_limit = limit;
}

void Canvas::set_antialias(Antialias antialias) {
  if (antialias.method == Antialias::Method::kSupersample) {
    sample_weights(antialias.samples, antialias.filter);  // validates the factor
  }
  antialias_ = antialias;
}

Rgba8 Canvas::source(int x, int y) const noexcept {
  if (!fill_pattern_) return color_;
  return fill_pattern_->at(x, y, pattern_origin_.x, pattern_origin_.y);
}

void Canvas::blend(int x, int y, double f) noexcept {
  if (!target_.contains(x, y)) return;
  Rgba8& b = target_(x, y);
  const double a = f * color_.a / 255.0;
  if (a >= 1) {
    b = color_;
    return;
  }
  auto mix = [a](std::uint8_t p, std::uint8_t q) {
    return static_cast<std::uint8_t>(std::lround(p * a + q * (1 - a)));
  };
  b = {mix(color_.r, b.r), mix(color_.g, b.g), mix(color_.b, b.b), mix(255, b.a)};
}

namespace {

inline void prefetch(const void* p) noexcept {
#if defined(__GNUC__)
  __builtin_prefetch(p, 1);
#else
  (void)p;
#endif
}

// P·f + B·(1 − f) per channel, f = coverage × P's alpha; in integers with rounding.
inline Rgba8 mix(Rgba8 p, Rgba8 b, unsigned f /* 0..255 */) noexcept {
  const unsigned a = (f * p.a + 127) / 255, na = 255 - a;
  auto c = [&](unsigned s, unsigned d) {
    return static_cast<std::uint8_t>((s * a + d * na + 127) / 255);
  };
  return {c(p.r, b.r), c(p.g, b.g), c(p.b, b.b), c(255, b.a)};
}

// A run of one opaque colour, four pixels per 16-byte store where SSE2 is available (every
// x86-64): a loop over a four-byte struct is not vectorized, and block copies start slowly on the
// short runs a shape's edges produce.
void store_run(Rgba8* row, int x0, int x1, Rgba8 color) noexcept {
  auto* p = reinterpret_cast<unsigned char*>(row + x0);
  const auto n = static_cast<std::size_t>(x1 - x0);
  std::uint32_t word;
  std::memcpy(&word, &color, sizeof word);
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128i four = _mm_set1_epi32(static_cast<int>(word));
  for (; i + 16 <= n; i += 16) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 4 * i), four);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 4 * i + 16), four);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 4 * i + 32), four);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 4 * i + 48), four);
  }
  for (; i + 4 <= n; i += 4) _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 4 * i), four);
#endif
  for (; i < n; ++i) std::memcpy(p + 4 * i, &word, sizeof word);
}

}  // namespace

void Canvas::paint_span(int y, int x0, int x1) noexcept {
  Rgba8* row = &target_(0, y);
  if (!fill_pattern_ && color_.a == 255) {
    store_run(row, x0, x1, color_);
    return;
  }
  for (int x = x0; x < x1; ++x) row[x] = mix(source(x, y), row[x], 255);
}

void Canvas::paint_coverage(const CoverageRun& run) noexcept {
  Rgba8* row = &target_(0, run.y);
  auto level_of = [](float f) { return f >= 1 ? 255u : static_cast<unsigned>(f * 255 + 0.5f); };
  if (run.coverage.empty()) {
    const unsigned level = level_of(run.constant);
    if (level == 0) return;
    if (level == 255) return paint_span(run.y, run.x0, run.x1);
    for (int x = run.x0; x < run.x1; ++x) row[x] = mix(source(x, run.y), row[x], level);
    return;
  }
  // Edge pixels are read as well as written, and the cache lines they sit in are scattered:
  // fetch the same stretch two rows up ahead of time, where the edge will be soon after (the
  // rasterizer sweeps rows bottom to top, and edges move little from one row to the next).
  if (run.y + 2 < target_.height()) {
    const Rgba8* ahead = &target_(0, run.y + 2);
    for (int x = run.x0; x < run.x1 + 16; x += 16) {
      prefetch(ahead + std::min(x, target_.width() - 1));
    }
  }
  for (int x = run.x0; x < run.x1; ++x) {
    const unsigned level = level_of(run.coverage[static_cast<std::size_t>(x - run.x0)]);
    if (level == 0) continue;
    const Rgba8 p = source(x, run.y);
    row[x] = level == 255 && p.a == 255 ? p : mix(p, row[x], level);
  }
}

void Canvas::fill(const Path& path, FillRule rule) {
  path.check_finite();
  if (fill_pattern_ && fill_pattern_->anchor() == PatternAnchor::kShape) {
    const Bounds b = path.bounds();
    if (b.empty()) return;
    const double limit = 1 << 30;
    pattern_origin_ = {static_cast<int>(std::clamp(std::floor(b.min.x), -limit, limit)),
                       static_cast<int>(std::clamp(std::floor(b.min.y), -limit, limit))};
  } else {
    pattern_origin_ = {0, 0};
  }
  const int w = target_.width(), h = target_.height();
  auto coverage = [this](const CoverageRun& run) { paint_coverage(run); };
  switch (antialias_.method) {
    case Antialias::Method::kOff:
      fill_path_rows(path, rule, w, h, [this](int, std::span<const Span> spans) {
        for (const Span& s : spans) paint_span(s.y, s.x_begin, s.x_end);
      });
      return;
    case Antialias::Method::kArea:
      rasterizer_.fill(path, rule, w, h, coverage);
      return;
    case Antialias::Method::kSupersample:
      fill_supersampled(path, rule, w, h, antialias_.samples, antialias_.filter, coverage);
      return;
  }
}

void Canvas::polygon(std::span<const glm::dvec2> points, FillRule rule) {
  if (points.size() < 3) {
    throw_invalid_argument("polygon", str_cat(points.size(), " vertices"), "needs at least 3");
  }
  fill(Path(points), rule);
}

std::vector<double> Canvas::dash_lengths() const {
  std::vector<double> lengths;
  for (int r : pattern_.runs()) lengths.push_back(r);
  return lengths;
}

void Canvas::stroke(std::span<const glm::dvec2> points, bool closed) {
  if (pattern_.solid()) {
    fill(raster::stroke(points, closed, stroke_), FillRule::kNonZero);
    return;
  }
  const std::vector<double> lengths = dash_lengths();
  Path all;
  for (const auto& piece : dash(points, closed, lengths)) {
    all.append(raster::stroke(piece, false, stroke_));
  }
  fill(all, FillRule::kNonZero);
}

void Canvas::line(glm::dvec2 p0, glm::dvec2 p1) {
  if (thin()) {
    thin_line(p0, p1);
  } else {
    const glm::dvec2 points[2] = {p0, p1};
    stroke(points, false);
  }
}

void Canvas::thin_line(glm::dvec2 p0, glm::dvec2 p1) {
  const bool antialias = antialias_.method == Antialias::Method::kArea;
  if (pattern_.solid() && !antialias && !slope_compensation_ && color_.a == 255) {
    draw_line(target_, p0, p1, color_);
    return;
  }
  for (double v : {p0.x, p0.y, p1.x, p1.y}) {
    if (!std::isfinite(v) || std::abs(v) > (1 << 24)) {
      throw_invalid_argument("styled line coordinate", v, "must be finite and within 2^24");
    }
  }
  // Slope compensation: the length of line each pixel stands for, over that of a 45° line.
  double intensity = 1;
  if (slope_compensation_) {
    const double dx = std::abs(p1.x - p0.x), dy = std::abs(p1.y - p0.y);
    const double major = std::max(dx, dy);
    if (major > 0) intensity = std::hypot(dx, dy) / major / std::numbers::sqrt2;
  }
  const bool steep = std::abs(p1.y - p0.y) > std::abs(p1.x - p0.x);
  if (antialias) {
    // The pattern index is the column (or row) counted from the start point.
    const double start = std::floor(steep ? p0.y : p0.x);
    wu_line(p0.x, p0.y, p1.x, p1.y, [&](int x, int y, double f) {
      const auto k = static_cast<std::int64_t>(std::abs((steep ? y : x) - start));
      if (pattern_.on(phase_ + k)) blend(x, y, f * intensity);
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
    if (pattern_.on(phase_ + k)) blend(x, y, intensity);
  });
  // The next segment starts at this one's last pixel, which keeps its pattern position.
  phase_ += std::max(std::abs(x1 - x0), std::abs(y1 - y0));
}

void Canvas::polyline(std::span<const glm::dvec2> p, LineMode mode) {
  if (mode == LineMode::kLines) {
    for (std::size_t i = 0; i + 1 < p.size(); i += 2) line(p[i], p[i + 1]);
    return;
  }
  if (!thin()) {
    stroke(p, mode == LineMode::kLineLoop);
    return;
  }
  for (std::size_t i = 0; i + 1 < p.size(); ++i) thin_line(p[i], p[i + 1]);
  if (mode == LineMode::kLineLoop && p.size() > 2) thin_line(p.back(), p.front());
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

namespace {

void check_radii(int rx, int ry) {
  if (rx < 0 || ry < 0 || rx > (1 << 20) || ry > (1 << 20)) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("radii ", rx, ", ", ry, ": must be in [0, 2^20]"));
  }
}

// The ellipse about the centre of pixel c, flattened to within a tenth of a pixel.
std::vector<glm::dvec2> ellipse_outline(glm::ivec2 c, int rx, int ry) {
  Contour unit;
  append_arc(unit, {0, 0}, std::max(rx, ry), 0, 2 * std::numbers::pi, 0.1);
  unit.pop_back();
  const double r = std::max(rx, ry);
  for (glm::dvec2& v : unit) v = glm::dvec2(c) + 0.5 + v * glm::dvec2(rx / r, ry / r);
  return unit;
}

}  // namespace

void Canvas::circle(glm::ivec2 c, int r, CircleAlgorithm algorithm) {
  check_radii(r, r);
  if (thin() && antialias_.method == Antialias::Method::kOff) {
    raster::circle(algorithm, c.x, c.y, r, [&](int x, int y) { plot(x, y); });
    return;
  }
  ellipse(c, r, r);
}

void Canvas::filled_circle(glm::ivec2 c, int r) {
  filled_ellipse(c, r, r);
}

void Canvas::ellipse(glm::ivec2 c, int rx, int ry) {
  check_radii(rx, ry);
  if (thin() && antialias_.method == Antialias::Method::kOff) {
    midpoint_ellipse(c.x, c.y, rx, ry, [&](int x, int y) { plot(x, y); });
    return;
  }
  if (rx == 0 || ry == 0) return;
  stroke(ellipse_outline(c, rx, ry), true);
}

void Canvas::filled_ellipse(glm::ivec2 c, int rx, int ry) {
  check_radii(rx, ry);
  if (antialias_.method == Antialias::Method::kOff) {
    // The integer midpoint spans, exactly the pixels the outline algorithms bound.
    pattern_origin_ = fill_pattern_ && fill_pattern_->anchor() == PatternAnchor::kShape
                          ? c - glm::ivec2(rx, ry)
                          : glm::ivec2(0, 0);
    for (const Span& s :
         rx == ry ? filled_circle_spans(c.x, c.y, rx) : filled_ellipse_spans(c.x, c.y, rx, ry)) {
      if (s.y < 0 || s.y >= target_.height()) continue;
      const int x0 = std::max(0, s.x_begin), x1 = std::min(target_.width(), s.x_end);
      if (x1 > x0) paint_span(s.y, x0, x1);
    }
    return;
  }
  if (rx == 0 || ry == 0) return;
  fill(Path(ellipse_outline(c, rx, ry)), FillRule::kNonZero);
}

void Canvas::arc(glm::dvec2 centre, double r, double a0, double a1, int n) {
  const std::vector<glm::dvec2> points = parametric_arc(centre, r, a0, a1, n);
  polyline(points, LineMode::kLineStrip);
}

}  // namespace facet::raster
