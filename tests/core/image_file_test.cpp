#include "facet/core/image_file.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"
#include "support/temp_dir.hpp"

namespace facet {
namespace {

using facet::testing::TempDir;

ImageRgba8 sample() {
  ImageRgba8 image(3, 2);
  image(0, 0) = {255, 0, 0, 255};
  image(1, 0) = {0, 255, 0, 128};
  image(2, 1) = {10, 20, 30, 255};
  return image;
}

TEST(ImageFile, DetectsTheFormatFromTheContent) {
  TempDir dir;
  write_image(dir.file("a.png"), sample());
  write_image(dir.file("b.ppm"), sample());
  std::filesystem::rename(dir.file("a.png"), dir.file("a.data"));  // extension is not consulted
  EXPECT_EQ(format_of(read_image(dir.file("a.data"))), PixelFormat::kRgba8);
  const auto ppm = std::get<ImageRgb8>(read_image(dir.file("b.ppm")));
  EXPECT_EQ(ppm(2, 1), (Rgb8{10, 20, 30}));
  EXPECT_EQ(ppm(1, 0), (Rgb8{0, 255, 0}));  // alpha dropped
}

TEST(ImageFile, WritesByExtension) {
  TempDir dir;
  write_image(dir.file("up.PNG"), sample());
  EXPECT_EQ(read_image_info(dir.file("up.PNG")).file_format, ImageFileFormat::kPng);
  write_image(dir.file("g.pgm"), sample());
  const auto gray = std::get<ImageGray8>(read_image(dir.file("g.pgm")));
  EXPECT_EQ(gray(0, 0), 76);  // luma of pure red
  write_image(dir.file("plain.pnm"), sample(), {.pnm_encoding = PnmEncoding::kPlain});
  const auto bytes = read_file(dir.file("plain.pnm"));
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 2), "P3");
  write_image(dir.file("gray.ppm"), ImageGray8(2, 2, std::uint8_t{9}));
  EXPECT_EQ(std::get<ImageRgb8>(read_image(dir.file("gray.ppm")))(1, 1), (Rgb8{9, 9, 9}));
}

TEST(ImageFile, UnknownExtensionIsAnArgumentErrorAndWritesNothing) {
  TempDir dir;
  try {
    write_image(dir.file("x.jpg"), sample());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("x.jpg"), std::string::npos);
  }
  EXPECT_THROW(format_for_path("noextension"), Error);
  EXPECT_THROW(format_for_path("dir.png/file"), Error);
  EXPECT_EQ(dir.listing(), "");
}

TEST(ImageFile, InfoDescribesTheFile) {
  TempDir dir;
  write_image(dir.file("a.png"), sample());
  ImageFileInfo info = read_image_info(dir.file("a.png"));
  EXPECT_EQ(info.width, 3);
  EXPECT_EQ(info.height, 2);
  EXPECT_EQ(info.channels, 4);
  EXPECT_EQ(info.bit_depth, 8);
  EXPECT_EQ(info.pixel_format, PixelFormat::kRgba8);

  info = read_image_info(dir.write("w.pgm", "P2 # wide\n2 1 4095\n0 4095\n"));
  EXPECT_EQ(info.file_format, ImageFileFormat::kPgm);
  EXPECT_EQ(info.encoding, "plain");
  EXPECT_EQ(info.maxval, 4095);
  EXPECT_EQ(info.bit_depth, 12);
  EXPECT_EQ(info.channels, 1);

  info = read_image_info(dir.write("b.pbm", "P1 2 2 0101"));
  EXPECT_EQ(info.file_format, ImageFileFormat::kPbm);
  EXPECT_EQ(info.bit_depth, 1);
}

TEST(ImageFile, UnsupportedAndBrokenFilesNameTheFile) {
  TempDir dir;
  const std::string text = dir.write("notes.txt", "hello");
  for (auto read : {+[](const std::string& p) { read_image(p); },
                    +[](const std::string& p) { read_image_info(p); }}) {
    try {
      read(text);
      FAIL();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInput);
      EXPECT_NE(std::string(e.what()).find("notes.txt: not a PNG or Netpbm"), std::string::npos);
    }
  }
  // `info` decodes the whole file, so a truncated raster is reported, not described.
  EXPECT_THROW(read_image_info(dir.write("t.ppm", "P6 4 4 255\n\x01")), Error);
}

}  // namespace
}  // namespace facet
