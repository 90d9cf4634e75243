// Bresenham and the midpoint line against an exact rational reference for every segment in a
// 33×33 grid, in both directions; the DDA's closeness and connectivity.
#include <cmath>
#include <cstdlib>
#include <random>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/dda_line.hpp"
#include "facet/raster/midpoint_line.hpp"

namespace facet::raster {
namespace {

using Pixels = std::vector<glm::ivec2>;

std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// The exact pixel set: for each step of the major axis, the nearest pixel to the ideal line in the
// minor axis, ties to the smaller coordinate (ceil(v − ½) with v exact as a fraction).
std::set<std::pair<int, int>> reference(int x0, int y0, int x1, int y1) {
  std::set<std::pair<int, int>> out;
  const int dx = x1 - x0, dy = y1 - y0;
  if (dx == 0 && dy == 0) return {{x0, y0}};
  const bool steep = std::abs(dy) > std::abs(dx);
  const int u0 = steep ? y0 : x0, u1 = steep ? y1 : x1, v0 = steep ? x0 : y0;
  const int du = u1 - u0, dv = steep ? dx : dy;
  const int step = du > 0 ? 1 : -1;
  for (int u = u0;; u += step) {
    // v = v0 + (u − u0)·dv/du = num/den with den = |du| > 0.
    const std::int64_t den = std::abs(du);
    const std::int64_t num = std::int64_t{v0} * den + std::int64_t{u - u0} * dv * (du > 0 ? 1 : -1);
    // ceil(num/den − ½) = −floor((den − 2num) / 2den)
    const int v = static_cast<int>(-floor_div(den - 2 * num, 2 * den));
    out.insert(steep ? std::pair{v, u} : std::pair{u, v});
    if (u == u1) break;
  }
  return out;
}

std::set<std::pair<int, int>> as_set(const Pixels& p) {
  std::set<std::pair<int, int>> s;
  for (glm::ivec2 v : p) s.insert({v.x, v.y});
  return s;
}

TEST(Lines, BresenhamAndMidpointMatchTheExactReferenceOnAGrid) {
  for (int x1 = -16; x1 <= 16; ++x1) {
    for (int y1 = -16; y1 <= 16; ++y1) {
      const auto ref = reference(0, 0, x1, y1);
      const Pixels b = bresenham_line_pixels(0, 0, x1, y1);
      const Pixels m = midpoint_line_pixels(0, 0, x1, y1);
      const Pixels back = bresenham_line_pixels(x1, y1, 0, 0);
      ASSERT_EQ(as_set(b), ref) << "bresenham to (" << x1 << ", " << y1 << ")";
      ASSERT_EQ(as_set(m), ref) << "midpoint to (" << x1 << ", " << y1 << ")";
      ASSERT_EQ(as_set(back), ref) << "bresenham from (" << x1 << ", " << y1 << ")";
      ASSERT_EQ(as_set(midpoint_line_pixels(x1, y1, 0, 0)), ref);
      // One pixel per step of the major axis, in plotting order from P0, 8-connected.
      ASSERT_EQ(b.size(), std::size_t(std::max(std::abs(x1), std::abs(y1)) + 1));
      ASSERT_EQ(b.front(), glm::ivec2(0, 0));
      ASSERT_EQ(b.back(), glm::ivec2(x1, y1));
      for (std::size_t i = 1; i < b.size(); ++i) {
        ASSERT_LE(std::abs(b[i].x - b[i - 1].x), 1);
        ASSERT_LE(std::abs(b[i].y - b[i - 1].y), 1);
      }
    }
  }
}

TEST(Lines, OffsetStartsAndTheTieRule) {
  // (0,0)–(4,1) has ties at x = 2 (ideal y = ½): the smaller y is taken, in both directions.
  EXPECT_EQ(bresenham_line_pixels(0, 0, 4, 1), (Pixels{{0, 0}, {1, 0}, {2, 0}, {3, 1}, {4, 1}}));
  EXPECT_EQ(bresenham_line_pixels(4, 1, 0, 0), (Pixels{{4, 1}, {3, 1}, {2, 0}, {1, 0}, {0, 0}}));
  EXPECT_EQ(as_set(bresenham_line_pixels(20, 10, 30, 18)), reference(20, 10, 30, 18));
  EXPECT_EQ(as_set(midpoint_line_pixels(-7, 3, 5, -2)), reference(-7, 3, 5, -2));
  // The textbook example: (20, 10) to (30, 18), p0 = 2·8 − 10 = 6.
  Trace trace;
  bresenham_line_pixels(20, 10, 30, 18, &trace);
  EXPECT_EQ(trace.steps()[0].values[2].value, 6);
}

TEST(Lines, DdaIsCloseAndConnectedAndHandlesZeroLength) {
  EXPECT_EQ(dda_line_pixels(3, 4, 3, 4), (Pixels{{3, 4}}));
  for (int x1 = -16; x1 <= 16; ++x1) {
    for (int y1 = -16; y1 <= 16; ++y1) {
      const Pixels d = dda_line_pixels(0.2, -0.3, x1 + 0.1, y1 - 0.2);
      for (std::size_t i = 1; i < d.size(); ++i) {
        ASSERT_LE(std::abs(d[i].x - d[i - 1].x), 1);
        ASSERT_LE(std::abs(d[i].y - d[i - 1].y), 1);
      }
      // Each pixel is within ½ + ε of the ideal line in the minor axis direction.
      const double dx = x1 - 0.1, dy = y1 + 0.1;
      const double len = std::hypot(dx, dy);
      for (glm::ivec2 p : d) {
        const double dist = len > 0 ? std::abs((p.x - 0.2) * dy - (p.y + 0.3) * dx) / len : 0;
        ASSERT_LE(dist, 0.75);
      }
    }
  }
}

TEST(Lines, BadCoordinatesAreErrors) {
  EXPECT_THROW(dda_line_pixels(0, 0, NAN, 1), Error);
  EXPECT_THROW(bresenham_line_pixels(0, 0, 2000000000, 1), Error);
}

}  // namespace
}  // namespace facet::raster

namespace facet::raster {
namespace {

TEST(Lines, ClippedBresenhamPlotsExactlyTheVisiblePixels) {
  const int w = 23, h = 17;
  std::mt19937 rng(6);
  std::uniform_int_distribution<int> c(-40, 60);
  for (int n = 0; n < 5000; ++n) {
    const int x0 = c(rng), y0 = c(rng), x1 = c(rng), y1 = c(rng);
    std::vector<glm::ivec2> want;
    bresenham_line(x0, y0, x1, y1, [&](int x, int y) {
      if (x >= 0 && y >= 0 && x < w && y < h) want.push_back({x, y});
    });
    std::vector<glm::ivec2> got;
    bresenham_line_clipped(x0, y0, x1, y1, w, h, [&](int x, int y) { got.push_back({x, y}); });
    ASSERT_EQ(got, want) << "(" << x0 << ", " << y0 << ") - (" << x1 << ", " << y1 << ")";
  }
}

TEST(Lines, ClippedBresenhamCostsTheCanvasNotTheCoordinates) {
  int count = 0;
  bresenham_line_clipped(-1000000000, -999999999, 1000000000, 1000000001, 100, 100,
                         [&](int x, int y) {
                           ++count;
                           EXPECT_TRUE(x >= 0 && y >= 0 && x < 100 && y < 100);
                         });
  EXPECT_GE(count, 98);
  EXPECT_LE(count, 100);
}

}  // namespace
}  // namespace facet::raster
