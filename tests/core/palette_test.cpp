#include "facet/core/palette.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

TEST(Palette, SizesAndAccess) {
  EXPECT_THROW(Palette(0), Error);
  EXPECT_THROW(Palette(65537), Error);
  Palette p(512);
  EXPECT_EQ(p.size(), 512);
  EXPECT_EQ(p[511], (Rgba8{0, 0, 0, 255}));
  p.set(300, {1, 2, 3, 255});
  EXPECT_EQ(p.at(300), (Rgba8{1, 2, 3, 255}));
  EXPECT_THROW(p.at(512), Error);
  EXPECT_THROW(p.set(-1, {}), Error);
}

TEST(Palette, GrayscaleAndColourCube) {
  const Palette g = Palette::grayscale(256);
  for (int i = 0; i < 256; ++i) EXPECT_EQ(g[i].r, i);
  const Palette cube = Palette::color_cube(8, 8, 4);  // the 3-3-2 palette
  EXPECT_EQ(cube.size(), 256);
  EXPECT_EQ(cube[0], (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(cube[255], (Rgba8{255, 255, 255, 255}));
  // index = (r·8 + g)·4 + b
  EXPECT_EQ(cube[(7 * 8 + 0) * 4 + 0], (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(cube[(0 * 8 + 7) * 4 + 0], (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(cube[3], (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(cube[(1 * 8 + 2) * 4 + 1], (Rgba8{36, 73, 85, 255}));
  EXPECT_THROW(Palette::color_cube(1, 8, 8), Error);
}

TEST(Palette, NearestEntry) {
  const Palette cube = Palette::color_cube(8, 8, 4);
  EXPECT_EQ(cube.nearest({250, 5, 3, 255}), (7 * 8 + 0) * 4 + 0);
  for (int i = 0; i < cube.size(); ++i) EXPECT_EQ(cube.nearest(cube[i]), i);
}

TEST(Palette, RotationForColourTableAnimation) {
  Palette p = Palette::grayscale(8);
  p.rotate(2, 5, 1);  // entries 2..5 move up one place; 5 wraps to 2
  EXPECT_EQ(p[0].r, 0);
  EXPECT_EQ(p[2].r, Palette::grayscale(8)[5].r);
  EXPECT_EQ(p[3].r, Palette::grayscale(8)[2].r);
  EXPECT_EQ(p[6].r, Palette::grayscale(8)[6].r);
  p.rotate(2, 5, -1);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(p[i], Palette::grayscale(8)[i]);
  p.rotate(0, 7, 8);  // a full turn
  for (int i = 0; i < 8; ++i) EXPECT_EQ(p[i], Palette::grayscale(8)[i]);
  EXPECT_THROW(p.rotate(5, 2, 1), Error);
  EXPECT_THROW(p.rotate(0, 8, 1), Error);
}

TEST(Palette, ApplyAndQuantize) {
  Palette p(300);
  p.set(299, {9, 9, 9, 255});
  IndexImage indices(2, 1);
  indices(1, 0) = 299;
  const ImageRgba8 out = apply_palette(indices.view(), p);
  EXPECT_EQ(out(1, 0), (Rgba8{9, 9, 9, 255}));
  EXPECT_EQ(out(0, 0), (Rgba8{0, 0, 0, 255}));
  indices(0, 0) = 300;
  try {
    apply_palette(indices.view(), p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pixel (0, 0) has index 300"), std::string::npos);
  }
  const Palette cube = Palette::color_cube(8, 8, 4);
  ImageRgb8 rgb(1, 1, Rgb8{255, 0, 0});
  const IndexImage q = quantize(rgb, cube);
  EXPECT_EQ(q(0, 0), (7 * 8 + 0) * 4 + 0);
  ImageGray8 gray_indices(1, 1, std::uint8_t{3});
  EXPECT_EQ(apply_palette(gray_indices.view(), cube)(0, 0), (Rgba8{0, 0, 255, 255}));
}

}  // namespace
}  // namespace facet
