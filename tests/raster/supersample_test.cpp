#include "facet/raster/supersample.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/area_coverage.hpp"
#include "raster/coverage_grid.hpp"

namespace facet::raster {
namespace {

std::vector<float> coverage(const Path& path, int n, SampleFilter filter, int w, int h) {
  testing::CoverageGrid grid(w, h);
  fill_supersampled(path, FillRule::kNonZero, w, h, n, filter, grid.sink());
  return grid.values();
}

TEST(Supersample, WeightedThreeByThreeIsTheTextbookMask) {
  const std::vector<double> w = sample_weights(3, SampleFilter::kWeighted);
  const double mask[9] = {1, 2, 1, 2, 4, 2, 1, 2, 1};
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(w[static_cast<std::size_t>(i)], mask[i] / 16);
  double box = 0;
  for (double v : sample_weights(5, SampleFilter::kBox)) box += v;
  EXPECT_NEAR(box, 1, 1e-12);
  EXPECT_THROW(sample_weights(0, SampleFilter::kBox), Error);
  EXPECT_THROW(sample_weights(17, SampleFilter::kBox), Error);
}

// With edges on the subpixel grid, the box filter counts exactly the covered area.
TEST(Supersample, BoxFilterCountsCoveredSubpixels) {
  const std::vector<glm::dvec2> rect = {{1.25, 2.5}, {3.75, 2.5}, {3.75, 4.0}, {1.25, 4.0}};
  const auto c = coverage(Path(rect), 4, SampleFilter::kBox, 6, 6);
  EXPECT_FLOAT_EQ(c[2 * 6 + 1], 0.75f * 0.5f);
  EXPECT_FLOAT_EQ(c[3 * 6 + 2], 1.0f);
  EXPECT_FLOAT_EQ(c[3 * 6 + 3], 0.75f);
  EXPECT_FLOAT_EQ(c[0], 0.0f);
}

// As n grows, supersampling converges on the exact area coverage: at 16×16 a pixel is off by at
// most about one subpixel row or column (1/16) and much less on average.
TEST(Supersample, ConvergesOnExactAreaCoverage) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> radius(5, 30);
  std::vector<glm::dvec2> poly;  // star-shaped, so simple: its area coverage is exact
  for (int i = 0; i < 9; ++i) {
    const double a = 2 * 3.14159265358979 * i / 9;
    poly.push_back(glm::dvec2(32, 32) + radius(rng) * glm::dvec2(std::cos(a), std::sin(a)));
  }
  const Path path(poly);
  testing::CoverageGrid grid(64, 64);
  fill_area_coverage(path, FillRule::kNonZero, 64, 64, grid.sink());
  const std::vector<float>& exact = grid.values();
  double worst = 0, sum = 0;
  const auto c = coverage(path, 16, SampleFilter::kBox, 64, 64);
  for (std::size_t i = 0; i < c.size(); ++i) {
    worst = std::max(worst, double(std::abs(c[i] - exact[i])));
    sum += std::abs(c[i] - exact[i]);
  }
  EXPECT_LE(worst, 2.0 / 16);
  EXPECT_LE(sum / double(c.size()), 0.005);
}

TEST(Supersample, OneSampleIsTheAliasedFill) {
  const std::vector<glm::dvec2> tri = {{0.3, 0.2}, {9.7, 3.1}, {4.2, 9.6}};
  const auto c = coverage(Path(tri), 1, SampleFilter::kBox, 10, 10);
  std::vector<float> spans(100, 0.0f);
  fill_polygon(tri, FillRule::kNonZero, 10, 10, [&](const Span& s) {
    for (int x = s.x_begin; x < s.x_end; ++x) spans[static_cast<std::size_t>(s.y * 10 + x)] = 1;
  });
  EXPECT_EQ(c, spans);
}

}  // namespace
}  // namespace facet::raster
