#include "facet/core/png.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/core/pnm.hpp"

namespace facet {
namespace {

ImageRgba8 gradient(int w, int h) {
  ImageRgba8 image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image(x, y) = {static_cast<std::uint8_t>(x * 255 / (w - 1)),
                     static_cast<std::uint8_t>(y * 255 / (h - 1)), 77,
                     static_cast<std::uint8_t>((x + y) % 256)};
  return image;
}

TEST(Png, RoundTripsEveryEightBitFormat) {
  const ImageRgba8 rgba = gradient(17, 9);
  const auto back = std::get<ImageRgba8>(decode_png(encode_png(rgba), "x"));
  ASSERT_EQ(back.width(), 17);
  ASSERT_EQ(back.height(), 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 17; ++x) ASSERT_EQ(back(x, y), rgba(x, y)) << x << "," << y;

  const ImageRgb8 rgb = to_rgb8(rgba);
  const auto rgb_back = std::get<ImageRgb8>(decode_png(encode_png(rgb), "x"));
  EXPECT_EQ(rgb_back(16, 8), rgb(16, 8));
  EXPECT_EQ(rgb_back(3, 2), rgb(3, 2));

  const ImageGray8 gray = to_gray8(rgba);
  const auto gray_back = std::get<ImageGray8>(decode_png(encode_png(gray), "x"));
  EXPECT_EQ(gray_back(5, 5), gray(5, 5));
}

TEST(Png, RowZeroIsTheBottomOfTheFile) {
  // PPM's layout is checked byte by byte in pnm_test; converting PNG → PPM must give a file whose
  // first pixel is the top-left one, i.e. image row height − 1.
  ImageRgb8 image(2, 3, Rgb8{0, 0, 0});
  image(0, 2) = {200, 100, 50};
  const auto png = encode_png(image);
  const auto ppm = encode_pnm(decode_png(png, "x"));
  EXPECT_EQ(ppm[11], 200);
  EXPECT_EQ(ppm[12], 100);
  EXPECT_EQ(ppm[13], 50);
}

TEST(Png, SubViewsEncodeOnlyTheirRectangle) {
  const ImageRgba8 image = gradient(8, 8);
  const auto part = std::get<ImageRgba8>(
      decode_png(encode_png(ImageView<const Rgba8>(image.sub(2, 3, 4, 2))), "x"));
  ASSERT_EQ(part.width(), 4);
  ASSERT_EQ(part.height(), 2);
  EXPECT_EQ(part(0, 0), image(2, 3));
  EXPECT_EQ(part(3, 1), image(5, 4));
}

void expect_input_error(const std::vector<std::uint8_t>& bytes, const std::string& needle,
                        const ImageLimits& limits = {}) {
  try {
    decode_png(bytes, "pic.png", limits);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("pic.png: ", 0), 0u) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(Png, MalformedTruncatedAndOversizedStreams) {
  const auto good = encode_png(gradient(32, 32));
  expect_input_error({}, "not a PNG file");
  expect_input_error({'P', '6', ' '}, "not a PNG file");

  // Cut inside the image data.
  std::vector<std::uint8_t> truncated(good.begin(), good.begin() + good.size() / 2);
  expect_input_error(truncated, "malformed PNG");
  // Only the signature.
  expect_input_error(std::vector<std::uint8_t>(good.begin(), good.begin() + 8), "malformed PNG");

  // A corrupted header chunk (bad CRC).
  std::vector<std::uint8_t> corrupt = good;
  corrupt[18] ^= 0xff;  // inside IHDR's width
  expect_input_error(corrupt, "malformed PNG");

  // Compressed data flipped: the zlib stream or its checksum fails.
  std::vector<std::uint8_t> scrambled = good;
  for (std::size_t i = 60; i < scrambled.size() - 20; ++i) scrambled[i] ^= 0x5a;
  expect_input_error(scrambled, "malformed PNG");

  expect_input_error(good, "exceeds the limit", ImageLimits{.max_side = 16, .max_pixels = 256});
  expect_input_error(good, "exceed the limit", ImageLimits{.max_side = 64, .max_pixels = 1000});
}

TEST(Png, CannotEncodeNonColourFormats) {
  ByteImageView view;
  view.format = PixelFormat::kStencil8;
  EXPECT_THROW(encode_png(view), Error);
}

}  // namespace
}  // namespace facet
