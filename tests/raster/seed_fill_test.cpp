// Seed fills: against the scan-line fill on the same region, 4- versus 8-connectivity at a
// diagonal boundary, a 4096×4096 region, and seeds outside the canvas.
#include "facet/raster/seed_fill.hpp"

#include <gtest/gtest.h>

#include "facet/core/image.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/polygon_fill.hpp"

namespace facet::raster {
namespace {

constexpr std::uint8_t kRegion = 1, kFill = 2, kBoundary = 3;

TEST(SeedFill, AllThreeFillExactlyTheScanLineRegion) {
  const std::vector<glm::dvec2> hexagon = {{10, 4.5}, {50.2, 8},  {60, 30},
                                           {44, 58},  {12.7, 52}, {4, 28}};
  ImageGray8 reference(64, 64);
  for (const Span& s : polygon_spans(hexagon, FillRule::kEvenOdd, 64, 64))
    for (int x = s.x_begin; x < s.x_end; ++x) reference(x, s.y) = kRegion;
  std::int64_t region = 0;
  for (auto p : reference.pixels()) region += p == kRegion;

  for (int method = 0; method < 3; ++method) {
    ImageGray8 image = reference;
    std::int64_t n = 0;
    if (method == 0) n = flood_fill(image.view(), 30, 30, kFill, Connectivity::kFour);
    if (method == 1) n = flood_fill(image.view(), 30, 30, kFill, Connectivity::kEight);
    if (method == 2) n = span_flood_fill(image.view(), 30, 30, kFill);
    EXPECT_EQ(n, region) << "method " << method;
    for (int i = 0; i < 64 * 64; ++i) {
      ASSERT_EQ(image.pixels()[i], reference.pixels()[i] == kRegion ? kFill : 0)
          << method << " " << i;
    }
  }
}

TEST(SeedFill, BoundaryFillStopsAtTheBoundaryOnlyWhenFourConnected) {
  // A diamond outlined by 8-connected lines: a 4-connected fill stays inside, an 8-connected one
  // slips through the diagonal steps.
  ImageGray8 image(41, 41);
  const int pts[4][2] = {{20, 2}, {38, 20}, {20, 38}, {2, 20}};
  for (int i = 0; i < 4; ++i) {
    bresenham_line(pts[i][0], pts[i][1], pts[(i + 1) % 4][0], pts[(i + 1) % 4][1],
                   [&](int x, int y) { image(x, y) = kBoundary; });
  }
  ImageGray8 four = image;
  const std::int64_t inside =
      boundary_fill(four.view(), 20, 20, kFill, kBoundary, Connectivity::kFour);
  EXPECT_EQ(four(0, 0), 0);
  EXPECT_GT(inside, 500);
  ImageGray8 eight = image;
  boundary_fill(eight.view(), 20, 20, kFill, kBoundary, Connectivity::kEight);
  EXPECT_EQ(eight(0, 0), kFill);  // leaked
}

TEST(SeedFill, LargeRegionsNeedNoRecursion) {
  ImageGray8 image(4096, 4096);
  EXPECT_EQ(span_flood_fill(image.view(), 2000, 3000, kFill), 4096LL * 4096);
  EXPECT_EQ(flood_fill(image.view(), 0, 0, kRegion, Connectivity::kFour), 4096LL * 4096);
}

TEST(SeedFill, EdgeCases) {
  ImageGray8 image(8, 8);
  EXPECT_THROW(flood_fill(image.view(), 8, 0, kFill), Error);
  EXPECT_THROW(span_flood_fill(image.view(), -1, 0, kFill), Error);
  EXPECT_THROW(boundary_fill(image.view(), 0, 99, kFill, kBoundary), Error);
  EXPECT_EQ(flood_fill(image.view(), 1, 1, std::uint8_t{0}), 0);  // already that colour
  image(3, 3) = kBoundary;
  EXPECT_EQ(boundary_fill(image.view(), 3, 3, kFill, kBoundary), 0);  // seed on the boundary
  ImageRgba8 rgba(4, 4, Rgba8{0, 0, 0, 255});
  EXPECT_EQ(flood_fill(rgba.view(), 0, 0, Rgba8{255, 0, 0, 255}), 16);
}

}  // namespace
}  // namespace facet::raster
