// Dithering and halftoning keep an image's mean intensity with only the allowed levels.
#include "facet/core/dither.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

TEST(Dither, BayerMatrices) {
  EXPECT_EQ(bayer_matrix(2), (std::vector<int>{0, 2, 3, 1}));
  EXPECT_EQ(bayer_matrix(4),
            (std::vector<int>{0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5}));
  // Every threshold appears once.
  std::vector<int> m = bayer_matrix(8);
  std::sort(m.begin(), m.end());
  for (int i = 0; i < 64; ++i) EXPECT_EQ(m[static_cast<std::size_t>(i)], i);
  EXPECT_THROW(bayer_matrix(3), Error);
}

ImageRgba8 gray(int w, int h, std::uint8_t v) {
  return ImageRgba8(w, h, Rgba8{v, v, v, 200});
}

double mean_red(const ImageRgba8& image) {
  double sum = 0;
  for (const Rgba8& p : image.pixels()) sum += p.r;
  return sum / static_cast<double>(image.pixel_count());
}

TEST(Dither, OrderedDitherLightsTheFractionOfEachTile) {
  // Bilevel with the 4 × 4 matrix: a gray of k/16 lights exactly k pixels of every tile.
  for (int k = 0; k <= 16; ++k) {
    const auto v = static_cast<std::uint8_t>(std::min(255, k * 16));
    const ImageRgba8 out = ordered_dither(gray(16, 8, v), 2, 4);
    int lit = 0;
    for (const Rgba8& p : out.pixels()) {
      ASSERT_TRUE(p.r == 0 || p.r == 255);
      ASSERT_EQ(p.a, 200);
      lit += p.r == 255;
    }
    const double expected = v / 255.0 * 16;  // per tile, of 16
    EXPECT_NEAR(lit / 8.0, expected, 1.0) << k;
  }
  // More levels: only the levels' values appear, and the mean stays.
  const ImageRgba8 out = ordered_dither(gray(32, 32, 100), 4, 8);
  for (const Rgba8& p : out.pixels())
    ASSERT_TRUE(p.r == 0 || p.r == 85 || p.r == 170 || p.r == 255);
  EXPECT_NEAR(mean_red(out), 100, 1.5);
}

TEST(Dither, FloydSteinbergKeepsTheMean) {
  ImageRgba8 ramp(64, 16);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 64; ++x) {
      const auto v = static_cast<std::uint8_t>(x * 4);
      ramp(x, y) = {v, static_cast<std::uint8_t>(255 - v), 128, 255};
    }
  }
  for (bool serpentine : {false, true}) {
    const ImageRgba8 out = floyd_steinberg(ramp, 2, serpentine);
    for (const Rgba8& p : out.pixels()) ASSERT_TRUE(p.r == 0 || p.r == 255);
    EXPECT_NEAR(mean_red(out), mean_red(ramp), 2.0);
    // Each band of 8 columns keeps its mean to within a few of its 128 pixels.
    for (int x0 = 0; x0 < 64; x0 += 8) {
      double band = 0, original = 0;
      for (int y = 0; y < 16; ++y) {
        for (int x = x0; x < x0 + 8; ++x) band += out(x, y).r, original += ramp(x, y).r;
      }
      EXPECT_NEAR(band / 128, original / 128, 255.0 * 4 / 128) << x0;
    }
  }
  // Black and white stay as they are.
  EXPECT_EQ(floyd_steinberg(gray(5, 5, 255), 2)(2, 2).r, 255);
  EXPECT_EQ(floyd_steinberg(gray(5, 5, 0), 2)(2, 2).r, 0);
  // A value on a level is exact.
  EXPECT_EQ(floyd_steinberg(gray(5, 5, 85), 4)(3, 1).r, 85);
  EXPECT_THROW(floyd_steinberg(gray(2, 2, 0), 1), Error);
}

TEST(Dither, HalftonePatternsNest) {
  for (int n : {2, 3, 4}) {
    ImageGray8 levels(n * n + 1, 1);
    for (int k = 0; k <= n * n; ++k)
      levels(k, 0) = static_cast<std::uint8_t>((k * 255 + (n * n) / 2) / (n * n));
    const ImageGray8 out = halftone(levels, n);
    ASSERT_EQ(out.width(), (n * n + 1) * n);
    ASSERT_EQ(out.height(), n);
    for (int k = 0; k <= n * n; ++k) {
      int lit = 0;
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const bool on = out(k * n + i, j) == 255;
          lit += on;
          // A dot lit at level k stays lit at every brighter level.
          if (on && k < n * n) {
            EXPECT_EQ(out((k + 1) * n + i, j), 255) << n << " " << k;
          }
        }
      }
      EXPECT_EQ(lit, k) << n;
    }
  }
  EXPECT_THROW(halftone(ImageGray8(1, 1), 5), Error);
}

}  // namespace
}  // namespace facet
