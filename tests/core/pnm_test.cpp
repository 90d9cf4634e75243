#include "facet/core/pnm.hpp"

#include <string>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

AnyImage decode(const std::string& s) {
  return decode_pnm(bytes_of(s), "test.pnm");
}

// Decoding must fail with kInput and a message containing `needle`.
void expect_input_error(const std::string& s, const std::string& needle) {
  try {
    decode(s);
    ADD_FAILURE() << "no error for: " << s.substr(0, 40);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << needle;
    EXPECT_EQ(std::string(e.what()).rfind("test.pnm:", 0), 0u) << e.what();
  }
}

TEST(Pnm, PlainPpmWithCommentsEverywhere) {
  const std::string file =
      "P3 # magic\n"
      "# a comment line\n"
      "2 # width\n"
      "# between width and height\n"
      "2\n"
      "255 # maxval\n"
      "255 0 0   0 255 0 # first (top) row\n"
      "0 0 255\t255 255 255\n";
  const auto image = std::get<ImageRgb8>(decode(file));
  ASSERT_EQ(image.width(), 2);
  ASSERT_EQ(image.height(), 2);
  // The file's first row is the top row, which is image row 1 (row 0 is the bottom).
  EXPECT_EQ(image(0, 1), (Rgb8{255, 0, 0}));
  EXPECT_EQ(image(1, 1), (Rgb8{0, 255, 0}));
  EXPECT_EQ(image(0, 0), (Rgb8{0, 0, 255}));
  EXPECT_EQ(image(1, 0), (Rgb8{255, 255, 255}));
}

TEST(Pnm, WhitespaceVariants) {
  // Tabs, CR LF, vertical tab, form feed and runs of blanks all separate fields.
  const auto image = std::get<ImageRgb8>(decode("P3\r\n1\t1\v\f255\r\n  1\r\n2\t3\r\n"));
  EXPECT_EQ(image(0, 0), (Rgb8{1, 2, 3}));
}

TEST(Pnm, MaxvalIsRescaledToEightBits) {
  // round(v · 255 / maxval)
  auto one = std::get<ImageRgb8>(decode("P3 3 1 1000  0 0 0  500 500 500  1000 999 2\n"));
  EXPECT_EQ(one(0, 0), (Rgb8{0, 0, 0}));
  EXPECT_EQ(one(1, 0), (Rgb8{128, 128, 128}));  // 127.5 rounds up
  EXPECT_EQ(one(2, 0), (Rgb8{255, 255, 1}));    // 254.7 → 255, 0.51 → 1
  auto bits = std::get<ImageGray8>(decode("P2 2 1 1  0 1"));
  EXPECT_EQ(bits(0, 0), 0);
  EXPECT_EQ(bits(1, 0), 255);
}

TEST(Pnm, RawPpmAndSixteenBitSamples) {
  std::string p6 = "P6\n2 1\n255\n";
  p6 += std::string("\x01\x02\x03\xff\x80\x00", 6);
  auto image = std::get<ImageRgb8>(decode(p6));
  EXPECT_EQ(image(0, 0), (Rgb8{1, 2, 3}));
  EXPECT_EQ(image(1, 0), (Rgb8{255, 128, 0}));

  // maxval 65535: two bytes per sample, most significant first.
  std::string wide = "P6 1 1 65535\n";
  wide += std::string("\xff\xff\x80\x00\x00\x80", 6);
  auto w = std::get<ImageRgb8>(decode(wide));
  EXPECT_EQ(w(0, 0), (Rgb8{255, 128, 0}));  // 0x8000·255/65535 = 127.5 → 128; 0x80 → 0.5 → 0
}

TEST(Pnm, RawHeaderEndsWithOneWhitespaceCharacter) {
  // The byte after maxval's single separator is pixel data, even if it is itself whitespace.
  std::string p5 = "P5 3 1 255\n";
  p5 += std::string("\x0a\x20\x09", 3);
  auto image = std::get<ImageGray8>(decode(p5));
  EXPECT_EQ(image(0, 0), 0x0a);
  EXPECT_EQ(image(1, 0), 0x20);
  EXPECT_EQ(image(2, 0), 0x09);
  // A comment right after maxval ends with the newline that separates the header.
  std::string commented = "P5 1 1 255# the end\n";
  commented += '\x07';
  EXPECT_EQ(std::get<ImageGray8>(decode(commented))(0, 0), 7);
}

TEST(Pnm, PgmPlainAndRaw) {
  auto plain = std::get<ImageGray8>(decode("P2\n# gray\n3 2\n15\n0 15 7\n1 2 3\n"));
  EXPECT_EQ(plain(0, 1), 0);
  EXPECT_EQ(plain(1, 1), 255);
  EXPECT_EQ(plain(2, 1), 119);  // 7·255/15 = 119
  EXPECT_EQ(plain(0, 0), 17);
  std::string raw = "P5 2 2 255\n";
  raw += std::string("\x01\x02\x03\x04", 4);
  auto r = std::get<ImageGray8>(decode(raw));
  EXPECT_EQ(r(0, 1), 1);
  EXPECT_EQ(r(1, 0), 4);
}

TEST(Pnm, PbmPlainAndRaw) {
  // Plain PBM digits need no separators; 1 is black.
  auto plain = std::get<ImageGray8>(decode("P1\n# bitmap\n4 2\n0110\n1 0 0 1\n"));
  EXPECT_EQ(plain(0, 1), 255);
  EXPECT_EQ(plain(1, 1), 0);
  EXPECT_EQ(plain(3, 1), 255);
  EXPECT_EQ(plain(0, 0), 0);
  EXPECT_EQ(plain(1, 0), 255);
  // Raw PBM rows are padded to whole bytes: 10 pixels take 2 bytes.
  std::string raw = "P4 10 2\n";
  raw += std::string("\xa0\x40\xff\xc0", 4);
  auto r = std::get<ImageGray8>(decode(raw));
  EXPECT_EQ(r(0, 1), 0);    // bit 1: black
  EXPECT_EQ(r(1, 1), 255);  // bit 0: white
  EXPECT_EQ(r(2, 1), 0);
  EXPECT_EQ(r(9, 1), 0);  // second byte 0x40: bit 1 is pixel 9
  EXPECT_EQ(r(8, 1), 255);
  for (int x = 0; x < 10; ++x) EXPECT_EQ(r(x, 0), 0);
}

TEST(Pnm, MalformedHeadersAreReportedWithTheLine) {
  expect_input_error("", "not a Netpbm file");
  expect_input_error("P7 1 1 255\n", "not a Netpbm file");
  expect_input_error("PX", "not a Netpbm file");
  expect_input_error("P3x 1 1 255", "followed by whitespace");
  expect_input_error("P3\n", "file ends before the width");
  expect_input_error("P3 4", "file ends before the height");
  expect_input_error("P3 4 \n\n abc", "test.pnm:3: expected the height");
  expect_input_error("P3 0 4 255\n", "at least 1");
  expect_input_error("P3 4 4 0\n", "maxval 0 is outside 1..65535");
  expect_input_error("P3 4 4 70000\n", "maxval is larger than 65536");
  expect_input_error("P3 4x 4 255\n", "unexpected character 'x' after the width");
  expect_input_error("P3 99999999999 1 255", "width is larger than");
}

TEST(Pnm, OversizedImagesAreRejectedBeforeAllocation) {
  expect_input_error("P6 40000 1 255\n", "exceeds the limit");
  expect_input_error("P6 30000 30000 255\n", "exceed the limit");
  const std::string small = "P5 5 5 255\n" + std::string(25, '\0');
  EXPECT_THROW(decode_pnm(bytes_of(small), "x", ImageLimits{.max_side = 4, .max_pixels = 16}),
               Error);
}

TEST(Pnm, TruncatedAndInvalidRasters) {
  expect_input_error("P6 2 2 255\n\x01\x02", "truncated pixel data: expected 12 bytes, found 2");
  expect_input_error("P6 2 1 65535\n" + std::string(6, '\0'), "expected 12 bytes, found 6");
  expect_input_error("P4 9 2\n\x01\x02\x03", "expected 4 bytes, found 3");
  expect_input_error("P3 2 1 255\n1 2 3 4 5", "truncated: expected 6 samples, found 5");
  expect_input_error("P1 3 1\n01", "truncated: expected 3 pixels, found 2");
  expect_input_error("P1 2 1\n02", "must be 0 or 1");
  expect_input_error("P3 1 1 100\n1 2 101", "sample 101 exceeds maxval 100");
  expect_input_error("P5 1 1 10\n\x0b", "sample 11 exceeds maxval 10");
  expect_input_error("P2 1 1 255\n-3", "expected the sample");
}

TEST(Pnm, HeaderAlone) {
  const PnmHeader h = decode_pnm_header(bytes_of("P5 # c\n 640 480 4095\n"), "x");
  EXPECT_EQ(h.magic, '5');
  EXPECT_EQ(h.width, 640);
  EXPECT_EQ(h.height, 480);
  EXPECT_EQ(h.maxval, 4095);
}

TEST(Pnm, EncodesTopRowFirstAndRoundTrips) {
  ImageRgb8 image(2, 2);
  image(0, 1) = {1, 2, 3};  // top-left
  image(1, 1) = {4, 5, 6};
  image(0, 0) = {7, 8, 9};
  image(1, 0) = {10, 11, 255};
  const auto raw = encode_pnm(image);
  const std::string expected_header = "P6\n2 2\n255\n";
  ASSERT_GE(raw.size(), expected_header.size() + 12);
  EXPECT_EQ(std::string(raw.begin(), raw.begin() + 11), expected_header);
  EXPECT_EQ(raw[11], 1);
  EXPECT_EQ(raw[14], 4);
  EXPECT_EQ(raw[17], 7);
  EXPECT_EQ(std::get<ImageRgb8>(decode_pnm(raw, "x")).pixels()[1], (Rgb8{10, 11, 255}));

  const auto plain = encode_pnm(image, PnmEncoding::kPlain);
  EXPECT_EQ(std::string(plain.begin(), plain.end()),
            "P3\n2 2\n255\n1 2 3 4 5 6\n7 8 9 10 11 255\n");
  const auto back = std::get<ImageRgb8>(decode_pnm(plain, "x"));
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) EXPECT_EQ(back(x, y), image(x, y));
}

TEST(Pnm, GrayEncodesAsPgmAndRgbaDropsAlpha) {
  ImageGray8 gray(3, 1);
  gray(1, 0) = 200;
  const auto pgm = encode_pnm(gray, PnmEncoding::kPlain);
  EXPECT_EQ(std::string(pgm.begin(), pgm.end()), "P2\n3 1\n255\n0 200 0\n");
  ImageRgba8 rgba(1, 1, Rgba8{5, 6, 7, 8});
  const auto ppm = encode_pnm(rgba);
  EXPECT_EQ(std::string(ppm.begin(), ppm.end()), std::string("P6\n1 1\n255\n\x05\x06\x07", 14));
}

}  // namespace
}  // namespace facet
