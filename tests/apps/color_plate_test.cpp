// The default demo: known colours at known places, identical pixels for any thread count, and
// the golden image.
#include <gtest/gtest.h>

#include "demos/demo.hpp"
#include "facet/core/image_compare.hpp"
#include "support/golden.hpp"

namespace facet::demos {
namespace {

ImageRgba8 render(const char* name, int w, int h, int threads) {
  ThreadPool pool(threads);
  return find_demo(name)->render(w, h, pool);
}

void expect_color(const ImageRgba8& image, int x, int y, Rgba8 want, int tolerance) {
  const Rgba8 got = image(x, y);
  EXPECT_NEAR(got.r, want.r, tolerance) << "at " << x << "," << y;
  EXPECT_NEAR(got.g, want.g, tolerance) << "at " << x << "," << y;
  EXPECT_NEAR(got.b, want.b, tolerance) << "at " << x << "," << y;
}

TEST(ColorPlate, HsvWheelHasHueByAngleAndWhiteCentre) {
  const ImageRgba8 wheel = render("hsv-wheel", 201, 201, 0);
  // The panel fills 201/(1 + 2/16) ≈ 178.7 px, centred: its disc has radius ≈ 89.3 around
  // (100.5, 100.5). At the centre the colour is white; pixel (180, 100) is at 0° and radius
  // 80 (S ≈ 0.89), so RGB ≈ (1, 0.11, 0.11); pixel (60, 169) is at ≈ 120.6°, also S ≈ 0.89.
  // The tolerance covers the variation of S and H across the pixel's 16 samples.
  expect_color(wheel, 100, 100, {255, 255, 255, 255}, 8);
  expect_color(wheel, 180, 100, {255, 28, 28, 255}, 6);
  expect_color(wheel, 60, 169, {28, 255, 30, 255}, 8);
  EXPECT_GT(wheel(60, 31).b, 240);  // 240°: blue
  EXPECT_LT(wheel(60, 31).g, 60);
  expect_color(wheel, 2, 2, {26, 26, 26, 255}, 1);  // background, grey 0.1
}

TEST(ColorPlate, RgbCubeHasWhiteCornerAndPrimariesAtItsCorners) {
  const ImageRgba8 cube = render("rgb-cube", 201, 201, 0);
  expect_color(cube, 100, 106, {255, 255, 255, 255}, 30);  // just below the white corner
  // The hexagon's top corner is blue, lower-right red, lower-left green.
  const Rgba8 top = cube(100, 180), right = cube(170, 60), left = cube(30, 60);
  EXPECT_GT(top.b, 200);
  EXPECT_LT(top.r, 100);
  EXPECT_GT(right.r, 200);
  EXPECT_LT(right.b, 120);
  EXPECT_GT(left.g, 200);
  EXPECT_LT(left.r, 120);
}

TEST(ColorPlate, ChromaticityDiagramShowsTheLocus) {
  const ImageRgba8 d = render("chromaticity", 230, 230, 0);
  // Panel ≈ 204 px at offset ≈ 12.8; chromaticity (x, y) sits at uv = ((x, y) + 0.06) / 0.92.
  auto at = [&](double x, double y) {
    const double s = 230 / (1 + 2 / 16.0), o = (230 - s) / 2;
    return d(int(o + (x + 0.06) / 0.92 * s), int(o + (y + 0.06) / 0.92 * s));
  };
  const Rgba8 green = at(0.2, 0.7), blue = at(0.16, 0.04), outside = at(0.6, 0.6);
  EXPECT_GT(green.g, 200);
  EXPECT_LT(green.r, 150);
  EXPECT_GT(blue.b, 200);
  EXPECT_NEAR(outside.r, 26, 1);  // background
  EXPECT_EQ(outside.r, outside.g);
  EXPECT_EQ(outside.g, outside.b);
}

TEST(ColorPlate, PixelsAreIdenticalForEveryThreadCount) {
  const ImageRgba8 reference = render("color-plate", 240, 90, 0);
  for (int threads : {1, 2, 3}) {
    EXPECT_TRUE(compare(reference, render("color-plate", 240, 90, threads)).identical())
        << threads << " threads";
  }
}

TEST(ColorPlate, MatchesTheGoldenImage) {
  // Tolerance: samples at panel edges test a floating-point distance against a width, and the
  // colours go through pow and atan2; a different compiler or libm may round a handful of edge
  // samples the other way, moving a pixel by up to 1/16 of the local contrast. Allow 1 level
  // everywhere and 0.5% of pixels to differ by more.
  const ImageRgba8 plate = render("color-plate", 480, 180, 2);
  FACET_EXPECT_GOLDEN(plate, "color_plate",
                      facet::testing::GoldenTolerance{.max_channel_diff = 1,
                                                      .max_differing_pixels = 480 * 180 / 200});
}

}  // namespace
}  // namespace facet::demos
