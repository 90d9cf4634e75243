#include "facet/core/image.hpp"

#include <cstdint>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

TEST(Image, DefaultConstructedIsEmptyAndAllocatesNothing) {
  ImageRgba8 image;
  EXPECT_TRUE(image.empty());
  EXPECT_EQ(image.data(), nullptr);
  EXPECT_EQ(image.width(), 0);
  EXPECT_EQ(image.pixel_count(), 0u);
}

TEST(Image, ConstructsZeroedOrFilled) {
  ImageGray8 zero(3, 2);
  for (auto p : zero.pixels()) EXPECT_EQ(p, 0);
  ImageRgb8 red(4, 3, Rgb8{255, 0, 0});
  EXPECT_EQ(red.pixel_count(), 12u);
  for (const auto& p : red.pixels()) EXPECT_EQ(p, (Rgb8{255, 0, 0}));
  DepthImage depth(2, 2, 1.0f);
  EXPECT_EQ(depth(1, 1), 1.0f);
  StencilImage stencil(2, 2);
  EXPECT_EQ(stencil.at(0, 1), 0);
  ImageRgbaF32 hdr(1, 1, glm::vec4(0.5f, 2.0f, -1.0f, 1.0f));
  EXPECT_EQ(hdr(0, 0).y, 2.0f);
}

TEST(Image, RejectsSizesBeyondTheLimitsBeforeAllocating) {
  EXPECT_THROW(ImageRgba8(0, 10), Error);
  EXPECT_THROW(ImageRgba8(10, -1), Error);
  EXPECT_THROW(ImageRgba8(32769, 1), Error);
  // 20000 × 20000 = 4·10^8 pixels > 2^28: must throw rather than try to allocate 1.6 GB.
  try {
    ImageRgba8 huge(20000, 20000);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("20000x20000"), std::string::npos) << e.what();
  }
  ImageLimits small{.max_side = 8, .max_pixels = 32};
  EXPECT_THROW(ImageGray8(9, 1, small), Error);
  EXPECT_THROW(ImageGray8(8, 8, small), Error);
  EXPECT_NO_THROW(ImageGray8(8, 4, small));
  // Limits can be raised explicitly.
  ImageLimits big{.max_side = 40000, .max_pixels = 1LL << 28};
  EXPECT_NO_THROW(ImageGray8(40000, 1, big));
}

TEST(Image, PixelsStartOnACacheLine) {
  const auto line_aligned = [](const void* p) {
    return reinterpret_cast<std::uintptr_t>(p) % 64 == 0;
  };
  for (int size : {1, 3, 17, 640, 1920}) {
    const ImageRgba8 rgba(size, size / 2 + 1);
    const DepthImage depth(size, 1, 1.0f);
    const ImageGray8 gray(size, 3);
    EXPECT_TRUE(line_aligned(rgba.data())) << size;
    EXPECT_TRUE(line_aligned(depth.data())) << size;
    EXPECT_TRUE(line_aligned(gray.data())) << size;
    const ImageRgba8 copy = rgba;
    EXPECT_TRUE(line_aligned(copy.data())) << size;
  }
}

TEST(Image, CheckedAccessThrowsOutsideAndUncheckedAccessAddressesRows) {
  ImageGray8 image(4, 3);
  image(1, 2) = 7;
  EXPECT_EQ(image.at(1, 2), 7);
  EXPECT_EQ(image.row(2)[1], 7);
  EXPECT_EQ(image.data()[2 * 4 + 1], 7);
  EXPECT_THROW(image.at(4, 0), Error);
  EXPECT_THROW(image.at(0, 3), Error);
  EXPECT_THROW(image.at(-1, 0), Error);
}

TEST(Image, SubViewsShareMemoryAndAreChecked) {
  ImageGray8 image(6, 5);
  auto sub = image.sub(2, 1, 3, 2);
  EXPECT_EQ(sub.width(), 3);
  EXPECT_EQ(sub.height(), 2);
  EXPECT_EQ(sub.stride(), 6);
  fill(sub, std::uint8_t{9});
  int nines = 0;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 6; ++x) {
      const bool inside = x >= 2 && x < 5 && y >= 1 && y < 3;
      EXPECT_EQ(image(x, y), inside ? 9 : 0) << x << "," << y;
      nines += image(x, y) == 9;
    }
  }
  EXPECT_EQ(nines, 6);
  auto subsub = sub.sub(1, 1, 2, 1);
  subsub(0, 0) = 1;
  EXPECT_EQ(image(3, 2), 1);
  EXPECT_THROW(image.sub(4, 0, 3, 1), Error);
  EXPECT_THROW(image.sub(0, 0, 1, 6), Error);
  EXPECT_THROW(sub.sub(0, 0, 4, 1), Error);
  EXPECT_THROW(sub.at(3, 0), Error);
}

TEST(Image, CopyBetweenViewsRequiresEqualSizes) {
  ImageGray8 a(3, 3, std::uint8_t{5});
  ImageGray8 b(5, 5);
  copy<std::uint8_t>(a.view(), b.sub(1, 1, 3, 3));
  EXPECT_EQ(b(1, 1), 5);
  EXPECT_EQ(b(3, 3), 5);
  EXPECT_EQ(b(0, 0), 0);
  EXPECT_EQ(b(4, 4), 0);
  EXPECT_THROW(copy<std::uint8_t>(a.view(), b.view()), Error);
}

TEST(Image, FlipsMirrorRowsAndColumns) {
  ImageGray8 image(3, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) image(x, y) = static_cast<std::uint8_t>(10 * y + x);
  flip_vertical(image.view());
  EXPECT_EQ(image(0, 0), 20);
  EXPECT_EQ(image(2, 1), 12);
  EXPECT_EQ(image(1, 2), 1);
  flip_horizontal(image.view());
  EXPECT_EQ(image(0, 0), 22);
  EXPECT_EQ(image(2, 2), 0);
  // Flipping a sub-view touches only its rectangle.
  ImageGray8 strip(2, 4);
  for (int y = 0; y < 4; ++y) strip(0, y) = static_cast<std::uint8_t>(y);
  flip_vertical(strip.sub(0, 1, 1, 3));
  EXPECT_EQ(strip(0, 0), 0);
  EXPECT_EQ(strip(0, 1), 3);
  EXPECT_EQ(strip(0, 3), 1);
}

TEST(Image, CopiesAreDeepAndMovesLeaveEmpty) {
  ImageRgba8 a(2, 2, Rgba8{1, 2, 3, 4});
  ImageRgba8 b = a;
  b(0, 0).r = 99;
  EXPECT_EQ(a(0, 0).r, 1);
  ImageRgba8 c = std::move(b);
  EXPECT_TRUE(b.empty());  // NOLINT(bugprone-use-after-move): moved-from state is specified
  EXPECT_EQ(c(0, 0).r, 99);
  a = c;
  EXPECT_EQ(a(0, 0).r, 99);
  a.fill(Rgba8{0, 0, 0, 0});
  EXPECT_EQ(c(0, 0).r, 99);
}

TEST(PixelFormat, NamesAndChannels) {
  EXPECT_EQ(to_string(PixelFormat::kRgbaF32), "rgba-f32");
  EXPECT_EQ(channel_count(PixelFormat::kRgb8), 3);
  EXPECT_EQ(channel_count(PixelFormat::kDepthF32), 1);
  EXPECT_EQ(channel_count(PixelFormat::kRgba8), 4);
}

}  // namespace
}  // namespace facet
