#include "facet/raster/area_coverage.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "facet/clip/sutherland_hodgman.hpp"
#include "facet/core/error.hpp"
#include "raster/coverage_grid.hpp"

namespace facet::raster {
namespace {

// Coverage of every pixel of a width × height canvas.
std::vector<float> coverage(const Path& path, FillRule rule, int width, int height) {
  testing::CoverageGrid grid(width, height);
  fill_area_coverage(path, rule, width, height, grid.sink());
  return grid.values();
}

// The exact area of a polygon inside pixel (x, y): the polygon clipped to the pixel's square.
double exact(std::span<const glm::dvec2> polygon, int x, int y) {
  const auto window = clip::ClipWindow::make(x, y, x + 1, y + 1);
  return 0.5 * std::abs(clip::signed_area(clip::sutherland_hodgman(polygon, window)));
}

TEST(AreaCoverage, RectangleWithFractionalEdgesIsExact) {
  const std::vector<glm::dvec2> rect = {{2.25, 1.75}, {5.5, 1.75}, {5.5, 4.0}, {2.25, 4.0}};
  const auto c = coverage(Path(rect), FillRule::kNonZero, 8, 6);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) {
      const double wx = std::max(0.0, std::min(x + 1.0, 5.5) - std::max<double>(x, 2.25));
      const double wy = std::max(0.0, std::min(y + 1.0, 4.0) - std::max<double>(y, 1.75));
      EXPECT_NEAR(c[static_cast<std::size_t>(y * 8 + x)], wx * wy, 1e-6) << x << "," << y;
    }
  }
}

// Every pixel of a random triangle matches the exact area of the triangle within that pixel,
// to float precision (the accumulation is in float: 1e-5 is a few ulps of the running sum).
TEST(AreaCoverage, TrianglesMatchExactPixelAreas) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5, 23.5);
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<glm::dvec2> t = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    const auto c = coverage(Path(t), FillRule::kNonZero, 24, 24);
    for (int y = 0; y < 24; ++y) {
      for (int x = 0; x < 24; ++x) {
        ASSERT_NEAR(c[static_cast<std::size_t>(y * 24 + x)], exact(t, x, y), 2e-5)
            << "trial " << trial << " pixel " << x << "," << y;
      }
    }
  }
}

TEST(AreaCoverage, TotalCoverageIsTheAreaOfASimplePolygon) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> radius(20, 90);
  std::vector<glm::dvec2> star;  // star-shaped, hence simple
  for (int i = 0; i < 50; ++i) {
    const double a = 2 * std::numbers::pi * i / 50, r = radius(rng);
    star.push_back({100 + r * std::cos(a), 100 + r * std::sin(a)});
  }
  double total = 0;
  for (float f : coverage(Path(star), FillRule::kEvenOdd, 200, 200)) total += f;
  EXPECT_NEAR(total, 0.5 * std::abs(clip::signed_area(star)), 1e-3 * total);
}

TEST(AreaCoverage, FillRulesDifferWhereTheWindingIsTwo) {
  // The same square twice: winding 2 inside.
  const std::vector<glm::dvec2> square = {{2, 2}, {8, 2}, {8, 8}, {2, 8}};
  Path twice(square);
  twice.add(square);
  EXPECT_FLOAT_EQ(coverage(twice, FillRule::kNonZero, 10, 10)[5 * 10 + 5], 1.0f);
  EXPECT_FLOAT_EQ(coverage(twice, FillRule::kEvenOdd, 10, 10)[5 * 10 + 5], 0.0f);
}

TEST(AreaCoverage, ReversedInnerContourIsAHole) {
  Path ring(std::vector<glm::dvec2>{{1, 1}, {9, 1}, {9, 9}, {1, 9}});
  ring.add(std::vector<glm::dvec2>{{3, 3}, {3, 7}, {7, 7}, {7, 3}});
  const auto c = coverage(ring, FillRule::kNonZero, 10, 10);
  EXPECT_FLOAT_EQ(c[5 * 10 + 5], 0.0f);
  EXPECT_FLOAT_EQ(c[2 * 10 + 2], 1.0f);
}

// Far-away vertices cost nothing extra and give the same coverage as the polygon clipped to the
// canvas first.
TEST(AreaCoverage, ClipsHugeCoordinatesToTheCanvas) {
  const std::vector<glm::dvec2> big = {{-1e9, -3e8}, {1e9, 20.3}, {15.5, 1e9}};
  const auto window = clip::ClipWindow::make(0, 0, 32, 32);
  const std::vector<glm::dvec2> clipped = clip::sutherland_hodgman(big, window);
  const auto a = coverage(Path(big), FillRule::kNonZero, 32, 32);
  const auto b = coverage(Path(clipped), FillRule::kNonZero, 32, 32);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-4) << i;
}

TEST(AreaCoverage, ShapesOutsideTheCanvasProduceNoRows) {
  int rows = 0;
  fill_area_coverage(Path(std::vector<glm::dvec2>{{-50, 5}, {-10, 5}, {-30, 20}}),
                     FillRule::kNonZero, 16, 16, [&](const CoverageRun&) { ++rows; });
  EXPECT_EQ(rows, 0);
}

TEST(AreaCoverage, RejectsNonFiniteVertices) {
  const std::vector<glm::dvec2> bad = {{0, 0}, {NAN, 1}, {1, 1}};
  EXPECT_THROW(fill_area_coverage(Path(bad), FillRule::kNonZero, 4, 4, [](const CoverageRun&) {}),
               Error);
}

}  // namespace
}  // namespace facet::raster
