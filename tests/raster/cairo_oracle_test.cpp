// Facet's fills and strokes against Cairo's image backend on the same shapes.
//
// Tolerances, in 8-bit levels. Facet's area coverage is exact for shapes that do not overlap
// themselves. Cairo's default antialiasing (its "tor" scan converter) is exact across a
// sub-scanline but samples 15 sub-scanlines per pixel, and it rounds vertices to 1/256 pixel, so
// a pixel that one edge crosses can differ by up to 1/15 of full scale (17 levels) and one that
// two edges cross by twice that: max ≤ 34. Over the pixels either renderer touches the mean
// stays below half a level for single shapes. Where a shape crosses itself inside a pixel, the
// cell method's accumulated area only approximates the coverage (as FreeType's and AGG's do), so
// those pixels are bounded by count instead. Without antialiasing both sample pixel centres, and
// differ only where an edge passes within Cairo's 1/256-pixel rounding of a centre.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "facet/raster/canvas.hpp"
#include "reference/cairo_reference.hpp"

namespace facet::raster {
namespace {

const Rgba8 kBackground{20, 30, 60, 255}, kInk{250, 220, 90, 255};

struct Difference {
  int max = 0;
  double mean = 0;           // over pixels where either image differs from the background
  std::int64_t over = 0;     // pixels with a channel off by more than 2
  std::int64_t over_34 = 0;  // … by more than 34
};

Difference difference(const ImageRgba8& a, const ImageRgba8& b) {
  Difference d;
  std::int64_t touched = 0, sum = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Rgba8 p = a(x, y), q = b(x, y);
      if (p == kBackground && q == kBackground) continue;
      ++touched;
      const int m = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
      d.max = std::max(d.max, m);
      d.over += m > 2;
      d.over_34 += m > 34;
      sum += m;
    }
  }
  d.mean = touched ? double(sum) / double(touched) : 0;
  return d;
}

std::vector<glm::dvec2> star(int points, glm::dvec2 c, double r0, double r1) {
  std::vector<glm::dvec2> s;
  for (int i = 0; i < points; ++i) {
    const double a = 2 * std::numbers::pi * i / points + 0.1;
    const double r = i % 2 ? r0 : r1;
    s.push_back(c + r * glm::dvec2(std::cos(a), std::sin(a)));
  }
  return s;
}

ImageRgba8 facet_fill(const Path& path, FillRule rule, bool antialias, int w, int h) {
  ImageRgba8 image(w, h, kBackground);
  Canvas canvas(image.view());
  canvas.set_color(kInk);
  canvas.set_antialias(antialias);
  canvas.fill(path, rule);
  return image;
}

ImageRgba8 cairo_fill(const Path& path, FillRule rule, bool antialias, int w, int h) {
  reference::CairoCanvas cairo(w, h, kBackground);
  cairo.set_color(kInk);
  cairo.set_antialias(antialias);
  cairo.fill(path, rule);
  return cairo.image();
}

TEST(CairoOracle, AntialiasedStarWithBothRules) {
  const Path s(star(100, {160, 120}, 40, 110));
  for (FillRule rule : {FillRule::kEvenOdd, FillRule::kNonZero}) {
    const Difference d =
        difference(facet_fill(s, rule, true, 320, 240), cairo_fill(s, rule, true, 320, 240));
    EXPECT_LE(d.max, 34);
    EXPECT_LE(d.mean, 1.0);
  }
}

// A pentagram and a bow-tie cross themselves: the pixels at the crossings differ; all others
// agree as above.
TEST(CairoOracle, SelfCrossingShapesDifferOnlyAtTheirCrossings) {
  const Path pentagram(std::vector<glm::dvec2>{
      {20.3, 20.2}, {300.1, 200.4}, {40.2, 220.6}, {280.7, 10.1}, {160.5, 230.3}});
  for (FillRule rule : {FillRule::kEvenOdd, FillRule::kNonZero}) {
    const Difference d = difference(facet_fill(pentagram, rule, true, 320, 240),
                                    cairo_fill(pentagram, rule, true, 320, 240));
    EXPECT_LE(d.mean, 1.0);
    EXPECT_LE(d.over_34, 10);  // five crossings, a pixel or two each
  }
}

TEST(CairoOracle, AliasedFillsAgreeAlmostEverywhere) {
  const Path s(star(100, {160, 120}, 40, 110));
  const Difference d = difference(facet_fill(s, FillRule::kNonZero, false, 320, 240),
                                  cairo_fill(s, FillRule::kNonZero, false, 320, 240));
  // The star's outline crosses about 8,000 pixels; a centre within 1/256 px of an edge falls
  // either way.
  EXPECT_LE(d.over, 200);
}

TEST(CairoOracle, AntialiasedSmallConvexPolygonsOverlapping) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(0, 1), radius(2, 12);
  ImageRgba8 ours(320, 240, kBackground);
  reference::CairoCanvas cairo(320, 240, kBackground);
  Canvas canvas(ours.view());
  canvas.set_antialias(true);
  for (int i = 0; i < 300; ++i) {
    const glm::dvec2 c{pos(rng) * 320, pos(rng) * 240};
    std::vector<glm::dvec2> p;  // a convex quadrilateral: vertices in angular order
    for (int k = 0; k < 4; ++k) {
      const double a = (k + pos(rng) * 0.8) * std::numbers::pi / 2;
      p.push_back(c + radius(rng) * glm::dvec2(std::cos(a), std::sin(a)));
    }
    const Rgba8 color{static_cast<std::uint8_t>(rng() % 256),
                      static_cast<std::uint8_t>(rng() % 256),
                      static_cast<std::uint8_t>(rng() % 256), 255};
    canvas.set_color(color);
    canvas.fill(Path(p), FillRule::kNonZero);
    cairo.set_color(color);
    cairo.fill(Path(p), FillRule::kNonZero);
  }
  const Difference d = difference(ours, cairo.image());
  EXPECT_LE(d.max, 34);
  EXPECT_LE(d.mean, 1.0);
}

TEST(CairoOracle, StrokesWithEveryCapAndJoin) {
  const std::vector<glm::dvec2> zig = {{30, 40}, {90, 200}, {150, 60}, {200, 190}, {290, 70}};
  for (LineCap cap : {LineCap::kButt, LineCap::kRound, LineCap::kSquare}) {
    for (LineJoin join : {LineJoin::kMiter, LineJoin::kRound, LineJoin::kBevel}) {
      for (bool closed : {false, true}) {
        const StrokeStyle style{.width = 13, .cap = cap, .join = join, .miter_limit = 4};
        ImageRgba8 ours(320, 240, kBackground);
        Canvas canvas(ours.view());
        canvas.set_color(kInk);
        canvas.set_antialias(true);
        canvas.fill(stroke(zig, closed, style), FillRule::kNonZero);
        reference::CairoCanvas cairo(320, 240, kBackground);
        cairo.set_color(kInk);
        cairo.stroke(zig, closed, style);
        const Difference d = difference(ours, cairo.image());
        EXPECT_LE(d.max, 34) << int(cap) << " " << int(join) << " " << closed;
        EXPECT_LE(d.mean, 1.0);
      }
    }
  }
}

}  // namespace
}  // namespace facet::raster
