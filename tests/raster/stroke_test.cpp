#include "facet/raster/stroke.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/area_coverage.hpp"
#include "raster/coverage_grid.hpp"

namespace facet::raster {
namespace {

// The area the stroke covers: its coverage summed over a canvas that holds it (the union of its
// pieces, whatever their overlaps, because the fill is non-zero).
double covered_area(const Path& path) {
  testing::CoverageGrid grid(200, 200);
  fill_area_coverage(path, FillRule::kNonZero, 200, 200, grid.sink());
  return grid.total();
}

Bounds bounds_of(std::span<const glm::dvec2> points, bool closed, const StrokeStyle& style) {
  return stroke(points, closed, style).bounds();
}

TEST(Stroke, ButtSquareAndRoundCapsOfASegment) {
  const std::vector<glm::dvec2> seg = {{50, 100}, {150, 100}};
  StrokeStyle style{.width = 10};
  EXPECT_NEAR(covered_area(stroke(seg, false, style)), 100 * 10, 1e-2);
  style.cap = LineCap::kSquare;
  EXPECT_NEAR(covered_area(stroke(seg, false, style)), 110 * 10, 1e-2);
  style.cap = LineCap::kRound;
  // Two half discs of radius 5, flattened to within 0.1 px: the polygon is inscribed, so a
  // little smaller than π r².
  const double round = covered_area(stroke(seg, false, style));
  EXPECT_LT(round, 1000 + std::numbers::pi * 25);
  EXPECT_GT(round, 1000 + std::numbers::pi * 25 - 2 * std::numbers::pi * 5 * 0.1);
}

TEST(Stroke, JoinsOfARightAngle) {
  // An L of two 50-pixel arms, width 10: two rectangles overlap in a 5×5 square at the inner
  // corner side; the outer corner gets a 5×5 square (miter), a triangle (bevel) or a quarter
  // disc (round).
  const std::vector<glm::dvec2> ell = {{50, 50}, {100, 50}, {100, 100}};
  const double arms = 2 * 50 * 10 - 5 * 5;  // the butt rectangles' union
  StrokeStyle style{.width = 10};
  style.join = LineJoin::kMiter;
  EXPECT_NEAR(covered_area(stroke(ell, false, style)), arms + 25, 1e-2);
  style.join = LineJoin::kBevel;
  EXPECT_NEAR(covered_area(stroke(ell, false, style)), arms + 12.5, 1e-2);
  // The quarter disc is flattened to chords at most 0.1 px inside it: the area lost is at most
  // the arc's length times that.
  style.join = LineJoin::kRound;
  const double round = covered_area(stroke(ell, false, style));
  EXPECT_LT(round, arms + std::numbers::pi * 25 / 4);
  EXPECT_GT(round, arms + std::numbers::pi * 25 / 4 - std::numbers::pi * 5 / 2 * 0.1);
}

TEST(Stroke, MiterLimitTurnsSharpMitersIntoBevels) {
  // A 20° turn back: the miter is width / sin(10°) ≈ 5.76 widths long.
  const double a = 20 * std::numbers::pi / 180;
  const std::vector<glm::dvec2> v = {
      {20, 100}, {120, 100}, {120 - 100 * std::cos(a), 100 + 100 * std::sin(a)}};
  StrokeStyle style{.width = 4, .join = LineJoin::kMiter, .miter_limit = 6};
  // The tip lies 2 / sin(10°) from the vertex along the outer bisector, 10° below +x.
  const double tip = 120 + 2 / std::sin(a / 2) * std::cos(a / 2);
  EXPECT_NEAR(bounds_of(v, false, style).max.x, tip, 1e-6);
  style.miter_limit = 5;
  EXPECT_LT(bounds_of(v, false, style).max.x, 122.01);
}

TEST(Stroke, ClosedSquareIsARing) {
  const std::vector<glm::dvec2> square = {{50, 50}, {150, 50}, {150, 150}, {50, 150}};
  const StrokeStyle style{.width = 10};
  // Outer 110², inner 90²; the middle stays empty.
  EXPECT_NEAR(covered_area(stroke(square, true, style)), 110.0 * 110 - 90.0 * 90, 1e-1);
  const Path ring = stroke(square, true, style);
  EXPECT_EQ(ring.contours().size(), 2u);
}

TEST(Stroke, EitherDirectionCoversTheSameArea) {
  const std::vector<glm::dvec2> zig = {{20, 20}, {60, 80}, {100, 30}, {140, 90}, {180, 40}};
  std::vector<glm::dvec2> zag(zig.rbegin(), zig.rend());
  for (LineJoin join : {LineJoin::kMiter, LineJoin::kRound, LineJoin::kBevel}) {
    const StrokeStyle style{.width = 7, .cap = LineCap::kRound, .join = join};
    EXPECT_NEAR(covered_area(stroke(zig, false, style)), covered_area(stroke(zag, false, style)),
                1e-2);
  }
}

TEST(Stroke, LonePointsDrawDotsExceptWithButtCaps) {
  const std::vector<glm::dvec2> dot = {{100, 100}, {100, 100}};
  EXPECT_TRUE(stroke(dot, false, {.width = 6}).empty());
  EXPECT_NEAR(covered_area(stroke(dot, false, {.width = 6, .cap = LineCap::kSquare})), 36, 1e-3);
  // An inscribed polygon within 0.1 px of the circle: at most the perimeter × 0.1 smaller.
  const double disc = covered_area(stroke(dot, false, {.width = 6, .cap = LineCap::kRound}));
  EXPECT_LT(disc, std::numbers::pi * 9);
  EXPECT_GT(disc, std::numbers::pi * 9 - 2 * std::numbers::pi * 3 * 0.1);
}

TEST(Stroke, ReversalGetsAHalfDiscUnderRoundJoins) {
  const std::vector<glm::dvec2> back = {{50, 100}, {150, 100}, {80, 100}};
  const StrokeStyle style{.width = 10, .join = LineJoin::kRound};
  EXPECT_NEAR(bounds_of(back, false, style).max.x, 155, 1e-6);
  const double area = covered_area(stroke(back, false, style));
  EXPECT_LT(area, 1000 + std::numbers::pi * 25 / 2);
  EXPECT_GT(area, 1000 + std::numbers::pi * 25 / 2 - std::numbers::pi * 5 * 0.1);
}

TEST(Stroke, RejectsBadStyles) {
  const std::vector<glm::dvec2> seg = {{0, 0}, {1, 1}};
  EXPECT_THROW(stroke(seg, false, {.width = 0}), Error);
  EXPECT_THROW(stroke(seg, false, {.width = NAN}), Error);
  EXPECT_THROW(stroke(seg, false, {.width = 1, .miter_limit = 0.5}), Error);
  const std::vector<glm::dvec2> bad = {{0, 0}, {INFINITY, 1}};
  EXPECT_THROW(stroke(bad, false, {}), Error);
}

}  // namespace
}  // namespace facet::raster
