#include "facet/raster/arcs.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/midpoint_circle.hpp"

namespace facet::raster {
namespace {

TEST(Arcs, ParametricArcHasNPlusOnePointsOnTheCircle) {
  const auto p = parametric_arc({5, 5}, 10, 0, std::numbers::pi / 2);
  ASSERT_EQ(p.size(), 31u);  // n = 30 segments, as in the slides
  EXPECT_NEAR(p.front().x, 15, 1e-12);
  EXPECT_NEAR(p.back().y, 15, 1e-12);
  for (glm::dvec2 q : p) EXPECT_NEAR(std::hypot(q.x - 5, q.y - 5), 10, 1e-12);
  EXPECT_THROW(parametric_arc({0, 0}, 0, 0, 1), Error);
  EXPECT_THROW(parametric_arc({0, 0}, 1, 1, 0), Error);
  EXPECT_THROW(parametric_arc({0, 0}, 1, 0, 7), Error);
  EXPECT_THROW(parametric_arc({0, 0}, 1, 0, 1, 0), Error);
}

TEST(Arcs, SectorAreaApproachesTheTrueArea) {
  const auto s = sector_polygon({0, 0}, 10, 0, std::numbers::pi / 3, 2000);
  double area2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const glm::dvec2 a = s[i], b = s[(i + 1) % s.size()];
    area2 += a.x * b.y - a.y * b.x;
  }
  EXPECT_NEAR(area2 / 2, 100 * std::numbers::pi / 6, 1e-3);
}

TEST(Arcs, DdaTrueCurveStaysOnTheCircleAndIsConnected) {
  for (double r : {3.0, 10.0, 57.0}) {
    const auto p = dda_arc_pixels({0, 0}, r, 0, 2 * std::numbers::pi);
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_NEAR(std::hypot(p[i].x, p[i].y), r, 0.75) << "r " << r;
      if (i > 0) {
        EXPECT_LE(std::abs(p[i].x - p[i - 1].x), 1);
        EXPECT_LE(std::abs(p[i].y - p[i - 1].y), 1);
      }
    }
    EXPECT_EQ(p.front(), p.back());  // a full turn closes
  }
}

TEST(Arcs, FilledDiscsIncludeTheirOutline) {
  for (int r : {0, 1, 5, 20}) {
    const auto spans = filled_circle_spans(0, 0, r);
    std::set<std::pair<int, int>> filled;
    for (const Span& s : spans)
      for (int x = s.x_begin; x < s.x_end; ++x) filled.insert({x, s.y});
    for (glm::ivec2 p : circle_pixels(CircleAlgorithm::kMidpoint, 0, 0, r)) {
      EXPECT_TRUE(filled.count({p.x, p.y}));
    }
    EXPECT_EQ(spans.size(), std::size_t(2 * r + 1));
  }
  const auto e = filled_ellipse_spans(3, 4, 10, 2);
  EXPECT_EQ(e.size(), 5u);
  EXPECT_EQ(e[2].x_begin, 3 - 10);
  EXPECT_EQ(e[2].x_end, 3 + 10 + 1);
}

}  // namespace
}  // namespace facet::raster
