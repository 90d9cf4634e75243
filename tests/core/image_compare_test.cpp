#include "facet/core/image_compare.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

TEST(ImageCompare, IdenticalImages) {
  ImageRgba8 a(4, 4, Rgba8{1, 2, 3, 4});
  const ImageDiff d = compare(a, a);
  EXPECT_TRUE(d.identical());
  EXPECT_EQ(d.differing_pixels, 0);
  EXPECT_TRUE(std::isinf(d.psnr));
}

TEST(ImageCompare, CountsChannelsPixelsAndPsnr) {
  ImageRgba8 a(10, 10, Rgba8{100, 100, 100, 255});
  ImageRgba8 b = a;
  b(3, 4).g = 110;  // +10 in green
  b(5, 5).r = 97;   // −3 in red
  const ImageDiff d = compare(a, b);
  EXPECT_EQ(d.max_channel_diff[0], 3);
  EXPECT_EQ(d.max_channel_diff[1], 10);
  EXPECT_EQ(d.max_channel_diff[2], 0);
  EXPECT_EQ(d.max_diff, 10);
  EXPECT_EQ(d.differing_pixels, 2);
  EXPECT_DOUBLE_EQ(d.differing_fraction, 0.02);
  // MSE over 400 samples = (100 + 9) / 400.
  EXPECT_NEAR(d.psnr, 10 * std::log10(255.0 * 255.0 / (109.0 / 400.0)), 1e-9);
  EXPECT_EQ(compare(a, b, 3).differing_pixels, 1);
  EXPECT_EQ(compare(a, b, 10).differing_pixels, 0);
}

TEST(ImageCompare, FloatImagesUsePeakOne) {
  DepthImage a(2, 1, 0.5f), b(2, 1, 0.5f);
  b(1, 0) = 0.25f;
  const ImageDiff d = compare(a, b);
  EXPECT_EQ(d.max_diff, 0.25);
  EXPECT_NEAR(d.psnr, 10 * std::log10(1.0 / (0.0625 / 2)), 1e-9);
}

TEST(ImageCompare, SizeMismatchIsAnError) {
  EXPECT_THROW(compare(ImageGray8(2, 2), ImageGray8(2, 3)), Error);
}

TEST(ImageCompare, DiffImageMarksDifferingPixelsInRed) {
  ImageGray8 a(3, 1, std::uint8_t{255});
  ImageGray8 b = a;
  b(1, 0) = 0;
  b(2, 0) = 254;
  const ImageRgba8 d = diff_image(a, b);
  EXPECT_EQ(d(0, 0), (Rgba8{64, 64, 64, 255}));  // equal: dim copy of the expected value
  EXPECT_EQ(d(1, 0), (Rgba8{255, 0, 0, 255}));   // full difference: full red
  EXPECT_EQ(d(2, 0).r, 128);                     // one step: still plainly red
  EXPECT_EQ(d(2, 0).g, 0);
  EXPECT_EQ(diff_image(a, b, 1)(2, 0), (Rgba8{64, 64, 64, 255}));  // within tolerance
}

}  // namespace
}  // namespace facet
