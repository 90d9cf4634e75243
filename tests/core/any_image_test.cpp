#include "facet/core/any_image.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace facet {
namespace {

TEST(AnyImage, ReportsFormatAndSize) {
  AnyImage image = ImageRgb8(5, 3);
  EXPECT_EQ(format_of(image), PixelFormat::kRgb8);
  EXPECT_EQ(width_of(image), 5);
  EXPECT_EQ(height_of(image), 3);
  const ByteImageView view(image);
  EXPECT_EQ(view.channels(), 3);
  EXPECT_EQ(view.row_bytes, 15);
}

TEST(AnyImage, GrayExpandsAndRgbReducesByRec601Luma) {
  ImageGray8 gray(1, 1, std::uint8_t{100});
  EXPECT_EQ(to_rgba8(gray)(0, 0), (Rgba8{100, 100, 100, 255}));
  EXPECT_EQ(to_rgb8(gray)(0, 0), (Rgb8{100, 100, 100}));
  ImageRgb8 rgb(3, 1);
  rgb(0, 0) = {255, 0, 0};
  rgb(1, 0) = {0, 255, 0};
  rgb(2, 0) = {255, 255, 255};
  const ImageGray8 y = to_gray8(rgb);
  EXPECT_EQ(y(0, 0), 76);   // 0.299 · 255 = 76.2
  EXPECT_EQ(y(1, 0), 150);  // 0.587 · 255 = 149.7
  EXPECT_EQ(y(2, 0), 255);
  ImageRgba8 rgba(1, 1, Rgba8{10, 20, 30, 40});
  EXPECT_EQ(to_rgb8(rgba)(0, 0), (Rgb8{10, 20, 30}));
}

TEST(AnyImage, SubViewsConvertWithTheirStride) {
  ImageRgba8 image(4, 4, Rgba8{0, 0, 0, 255});
  image(2, 3) = {9, 8, 7, 6};
  const ImageRgb8 part = to_rgb8(ImageView<const Rgba8>(image.sub(2, 2, 2, 2)));
  EXPECT_EQ(part.width(), 2);
  EXPECT_EQ(part(0, 1), (Rgb8{9, 8, 7}));
}

TEST(AnyImage, FloatQuantizesWithClampingAndRounding) {
  ImageRgbaF32 f(2, 1);
  f(0, 0) = {0.5f, 1.5f, -0.2f, 1.0f};
  f(1, 0) = {std::numeric_limits<float>::quiet_NaN(), 0.002f, 0.998f, 0.0f};
  const ImageRgba8 q = to_rgba8(f);
  EXPECT_EQ(q(0, 0), (Rgba8{128, 255, 0, 255}));
  EXPECT_EQ(q(1, 0), (Rgba8{0, 1, 254, 0}));
}

}  // namespace
}  // namespace facet
