// Midpoint and Bresenham circles against their selection criteria, and the midpoint ellipse.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/midpoint_circle.hpp"
#include "facet/raster/midpoint_ellipse.hpp"

namespace facet::raster {
namespace {

std::set<std::pair<int, int>> as_set(const std::vector<glm::ivec2>& p) {
  std::set<std::pair<int, int>> s;
  for (glm::ivec2 v : p) s.insert({v.x, v.y});
  return s;
}

// Every pixel has `min_neighbours` 8-neighbours on the curve (2 for a closed curve; the tips of a
// very flat ellipse, one pixel tall, have 1).
void expect_closed_8_connected_and_symmetric(const std::set<std::pair<int, int>>& s,
                                             int min_neighbours = 2) {
  for (auto [x, y] : s) {
    EXPECT_TRUE(s.count({-x, y}) && s.count({x, -y})) << x << "," << y;
    int neighbours = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) neighbours += (dx || dy) && s.count({x + dx, y + dy});
    EXPECT_GE(neighbours, min_neighbours) << "neighbours of a curve pixel: " << x << "," << y;
  }
}

TEST(Circles, MidpointChoosesThePixelWhoseMidpointsBracketTheCircle) {
  for (int r = 1; r <= 60; ++r) {
    const auto pixels = circle_pixels(CircleAlgorithm::kMidpoint, 0, 0, r);
    const auto s = as_set(pixels);
    EXPECT_EQ(s.size(), pixels.size()) << "no pixel is plotted twice (r = " << r << ")";
    for (auto [x, y] : s) {
      if (x < 0 || y < x) continue;  // the first octant; the rest is symmetric
      // (y − ½)² < r² − x² < (y + ½)², in integers: 1 − y ≤ r² − x² − y² ≤ y.
      const int residual = r * r - x * x - y * y;
      ASSERT_GE(residual, 1 - y) << "r " << r << " at " << x << "," << y;
      ASSERT_LE(residual, y) << "r " << r << " at " << x << "," << y;
    }
    expect_closed_8_connected_and_symmetric(s);
    EXPECT_TRUE(s.count({r, 0}) && s.count({0, r}) && s.count({-r, 0}) && s.count({0, -r}));
  }
}

TEST(Circles, BresenhamKeepsTheCandidateWithTheSmallerResidual) {
  for (int r = 1; r <= 60; ++r) {
    const auto s = as_set(circle_pixels(CircleAlgorithm::kBresenham, 0, 0, r));
    for (auto [x, y] : s) {
      if (x <= 0 || y < x) continue;
      const int here = std::abs(x * x + y * y - r * r);
      ASSERT_LE(here, std::abs(x * x + (y - 1) * (y - 1) - r * r)) << r << " " << x << "," << y;
      ASSERT_LE(here, std::abs(x * x + (y + 1) * (y + 1) - r * r)) << r << " " << x << "," << y;
    }
    expect_closed_8_connected_and_symmetric(s);
  }
  EXPECT_EQ(circle_pixels(CircleAlgorithm::kMidpoint, 5, 6, 0), (std::vector<glm::ivec2>{{5, 6}}));
  EXPECT_THROW(circle_pixels(CircleAlgorithm::kMidpoint, 0, 0, -1), Error);
}

TEST(Circles, TheTextbookTableForRadiusTen) {
  // Octant of r = 10: (0,10) (1,10) (2,10) (3,10) (4,9) (5,9) (6,8) (7,7).
  Trace trace;
  circle_pixels(CircleAlgorithm::kMidpoint, 0, 0, 10, &trace);
  std::vector<std::pair<int, int>> octant;
  for (const TraceStep& s : trace.steps()) {
    if (s.label == "k") octant.push_back({int(s.values[0].value), int(s.values[1].value)});
  }
  EXPECT_EQ(octant, (std::vector<std::pair<int, int>>{
                        {0, 10}, {1, 10}, {2, 10}, {3, 10}, {4, 9}, {5, 9}, {6, 8}, {7, 7}}));
}

TEST(Ellipses, EqualRadiiGiveTheMidpointCircle) {
  for (int r = 1; r <= 40; ++r) {
    EXPECT_EQ(as_set(ellipse_pixels(0, 0, r, r)),
              as_set(circle_pixels(CircleAlgorithm::kMidpoint, 0, 0, r)))
        << "r = " << r;
  }
}

TEST(Ellipses, PixelsHugTheEllipseAndConnect) {
  for (int rx = 1; rx <= 30; rx += 3) {
    for (int ry = 1; ry <= 30; ry += 2) {
      const auto s = as_set(ellipse_pixels(0, 0, rx, ry));
      expect_closed_8_connected_and_symmetric(s, std::min(rx, ry) >= 2 ? 2 : 1);
      for (auto [x, y] : s) {
        // Within one pixel of the ideal curve: the implicit function changes sign within the
        // pixel's neighbourhood.
        auto f = [&](double px, double py) {
          return px * px / (rx * rx) + py * py / (ry * ry) - 1;
        };
        const double lo =
            std::min({f(x - 1, y), f(x, y - 1), f(x, y), f(std::abs(x) - 1.0, std::abs(y) - 1.0)});
        const double hi =
            std::max({f(x + 1, y), f(x, y + 1), f(x, y), f(std::abs(x) + 1.0, std::abs(y) + 1.0)});
        ASSERT_LE(lo, 0) << rx << "x" << ry << " at " << x << "," << y;
        ASSERT_GE(hi, 0) << rx << "x" << ry << " at " << x << "," << y;
      }
      EXPECT_TRUE(s.count({rx, 0}) && s.count({0, ry}));
    }
  }
  EXPECT_EQ(ellipse_pixels(0, 0, 3, 0).size(), 7u);  // flat: a line
  EXPECT_EQ(ellipse_pixels(0, 0, 0, 3).size(), 7u);
  EXPECT_THROW(ellipse_pixels(0, 0, -1, 3), Error);
}

}  // namespace
}  // namespace facet::raster
