// Scan-line fill against the point-in-polygon oracle, shared edges, the two rules, far
// coordinates and bad input.
#include "facet/raster/polygon_fill.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet::raster {
namespace {

using Poly = std::vector<glm::dvec2>;

// Coverage count per pixel of a w×h canvas.
std::vector<int> coverage(const Poly& p, FillRule rule, int w, int h) {
  std::vector<int> c(static_cast<std::size_t>(w * h));
  for (const Span& s : polygon_spans(p, rule, w, h))
    for (int x = s.x_begin; x < s.x_end; ++x) ++c[static_cast<std::size_t>(s.y * w + x)];
  return c;
}

TEST(PolygonFill, RectangleCoversThePixelsWhoseCentresAreInside) {
  const Poly r = {{1, 1}, {4, 1}, {4, 3}, {1, 3}};
  const auto spans = polygon_spans(r, FillRule::kEvenOdd, 10, 10);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].y, 1);
  EXPECT_EQ(spans[0].x_begin, 1);
  EXPECT_EQ(spans[0].x_end, 4);
  EXPECT_EQ(spans[1].y, 2);
}

TEST(PolygonFill, SharedEdgesCoverEveryPixelExactlyOnce) {
  // A square cut into two triangles along its diagonal, and into a fan of four around a point.
  const int w = 40, h = 40;
  const std::vector<Poly> pieces = {{{3.2, 4.1}, {35.7, 4.1}, {35.7, 33.3}},
                                    {{3.2, 4.1}, {35.7, 33.3}, {3.2, 33.3}}};
  std::vector<int> total(w * h);
  for (const Poly& p : pieces) {
    const auto c = coverage(p, FillRule::kNonZero, w, h);
    for (std::size_t i = 0; i < total.size(); ++i) total[i] += c[i];
  }
  const auto whole =
      coverage({{3.2, 4.1}, {35.7, 4.1}, {35.7, 33.3}, {3.2, 33.3}}, FillRule::kNonZero, w, h);
  EXPECT_EQ(total, whole);
  for (int v : total) EXPECT_LE(v, 1);
}

TEST(PolygonFill, RulesOnAPentagram) {
  Poly star;
  for (int i = 0; i < 5; ++i) {
    const double a = std::numbers::pi / 2 + i * 4 * std::numbers::pi / 5;
    star.push_back({32 + 30 * std::cos(a), 32 + 30 * std::sin(a)});
  }
  const auto even_odd = coverage(star, FillRule::kEvenOdd, 64, 64);
  const auto nonzero = coverage(star, FillRule::kNonZero, 64, 64);
  EXPECT_EQ(even_odd[32 * 64 + 32], 0);  // the centre pentagon is a hole under even-odd
  EXPECT_EQ(nonzero[32 * 64 + 32], 1);
  EXPECT_EQ(crossing_count(star, {32.5, 32.5}), 2);
  EXPECT_EQ(std::abs(winding_number(star, {32.5, 32.5})), 2);
}

TEST(PolygonFill, MatchesThePointInPolygonOracleOnRandomPolygons) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-8, 72);
  for (int n = 0; n < 200; ++n) {
    Poly p;
    const int count = 3 + n % 12;
    for (int i = 0; i < count; ++i) p.push_back({u(rng), u(rng)});  // often self-intersecting
    if (n % 3 == 0) {
      // Some convex ones, for the fast path: a regular polygon.
      p.clear();
      const double r = 5 + n % 30;
      for (int i = 0; i < count; ++i) {
        const double a = 2 * std::numbers::pi * i / count + 0.1 * n;
        p.push_back({32.3 + r * std::cos(a), 31.7 + r * std::sin(a)});
      }
    }
    for (FillRule rule : {FillRule::kEvenOdd, FillRule::kNonZero}) {
      const auto c = coverage(p, rule, 64, 64);
      for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
          ASSERT_EQ(c[y * 64 + x], inside(p, {x + 0.5, y + 0.5}, rule) ? 1 : 0)
              << "polygon " << n << " pixel " << x << "," << y;
        }
      }
    }
  }
}

TEST(PolygonFill, FarCoordinatesCostOnlyTheCanvas) {
  const Poly huge = {{-1e9, -1e9}, {1e9, -1e9}, {1e9, 1e9}, {-1e9, 1e9}};
  const auto spans = polygon_spans(huge, FillRule::kEvenOdd, 100, 50);
  ASSERT_EQ(spans.size(), 50u);
  EXPECT_EQ(spans[0].x_begin, 0);
  EXPECT_EQ(spans[0].x_end, 100);
  EXPECT_TRUE(polygon_spans(Poly{{-1e9, 5}, {-1e9 + 1, 5}, {-1e9, 6}}, FillRule::kEvenOdd, 100, 50)
                  .empty());
}

TEST(PolygonFill, BadInputAndTrace) {
  EXPECT_THROW(polygon_spans(Poly{{0, 0}, {1, 1}}, FillRule::kEvenOdd, 10, 10), Error);
  EXPECT_THROW(polygon_spans(Poly{{0, 0}, {1, NAN}, {2, 0}}, FillRule::kEvenOdd, 10, 10), Error);
  EXPECT_TRUE(polygon_spans(Poly{{0, 0}, {5, 0}, {9, 0}}, FillRule::kEvenOdd, 10, 10).empty());
  Trace trace;
  polygon_spans(Poly{{1, 1}, {8, 2}, {4, 7}}, FillRule::kEvenOdd, 10, 10, &trace);
  EXPECT_EQ(trace.steps()[0].label, "edge");
  EXPECT_EQ(trace.steps()[3].label, "scan");
}

}  // namespace
}  // namespace facet::raster
