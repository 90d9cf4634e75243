#include "facet/raster/canvas.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/bresenham_line.hpp"

namespace facet::raster {
namespace {

const Rgba8 kRed{255, 0, 0, 255}, kBlack{0, 0, 0, 255};

int count(const ImageRgba8& image, Rgba8 c) {
  int n = 0;
  for (const Rgba8& p : image.pixels()) n += p == c;
  return n;
}

TEST(Canvas, LinesUseThePixelContainingEachEndpoint) {
  ImageRgba8 image(32, 32, kBlack);
  draw_line(image.view(), {2.9, 3.1}, {20.2, 9.99}, kRed);  // pixels (2,3) to (20,9)
  ImageRgba8 expected(32, 32, kBlack);
  bresenham_line(2, 3, 20, 9, [&](int x, int y) { expected(x, y) = kRed; });
  EXPECT_EQ(std::vector<Rgba8>(image.pixels().begin(), image.pixels().end()),
            std::vector<Rgba8>(expected.pixels().begin(), expected.pixels().end()));
}

TEST(Canvas, MoveToLineToAndPolylineModes) {
  ImageRgba8 a(40, 40, kBlack), b(40, 40, kBlack);
  Canvas ca(a.view());
  ca.set_color(kRed);
  ca.move_to({5, 5});
  ca.line_to({30, 5});
  ca.line_to({30, 30});
  EXPECT_EQ(ca.position(), glm::dvec2(30, 30));
  const std::vector<glm::dvec2> strip = {{5, 5}, {30, 5}, {30, 30}};
  Canvas(b.view()).polyline(strip, LineMode::kLineStrip);  // white
  EXPECT_EQ(count(a, kRed), 26 + 25);
  EXPECT_EQ(count(b, Rgba8{255, 255, 255, 255}), 26 + 25);
  // GL_LINES pairs vertices and ignores an odd last one; GL_LINE_LOOP closes.
  ImageRgba8 lines(40, 40, kBlack), loop(40, 40, kBlack);
  const std::vector<glm::dvec2> three = {{5, 5}, {30, 5}, {30, 30}};
  draw_polyline(lines.view(), three, LineMode::kLines, kRed);
  EXPECT_EQ(count(lines, kRed), 26);
  draw_polyline(loop.view(), three, LineMode::kLineLoop, kRed);
  EXPECT_EQ(count(loop, kRed), 26 + 25 + 24);  // the diagonal adds 26 minus its two shared ends
}

TEST(Canvas, RectAndFilledShapes) {
  ImageRgba8 image(20, 20, kBlack);
  Canvas c(image.view());
  c.set_color(kRed);
  c.rect({2, 3}, {7, 5});  // pixel centres inside: x 2..6, y 3..4
  EXPECT_EQ(count(image, kRed), 5 * 2);
  c.set_color(Rgba8{0, 255, 0, 255});
  c.filled_circle({10, 10}, 3);
  EXPECT_EQ(image(10, 13), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(image(10, 10), (Rgba8{0, 255, 0, 255}));
}

TEST(Canvas, IndexedColour) {
  ImageRgba8 image(4, 4, kBlack);
  Canvas c(image.view());
  const Palette cube = Palette::color_cube(8, 8, 4);
  c.set_color_index(cube, (7 * 8 + 0) * 4 + 0);
  c.plot(1, 1);
  EXPECT_EQ(image(1, 1), kRed);
  EXPECT_THROW(c.set_color_index(cube, 256), Error);
}

TEST(Canvas, ShapesPartlyOrFarOutsideAreClippedCheaply) {
  ImageRgba8 image(64, 48, kBlack);
  Canvas c(image.view());
  c.circle({0, 0}, 30);
  c.ellipse({63, 47}, 40, 10);
  c.filled_circle({-5, 20}, 10);
  c.arc({32, 24}, 100, 0, std::numbers::pi);
  c.line({-1e9, -1e9}, {1e9, 1e9});     // the diagonal
  c.line({-1e15, 10.5}, {1e15, 10.5});  // a whole row, via the far-line path
  EXPECT_EQ(image(20, 20), (Rgba8{255, 255, 255, 255}));
  for (int x = 0; x < 64; ++x) EXPECT_EQ(image(x, 10), (Rgba8{255, 255, 255, 255})) << x;
  EXPECT_THROW(c.line({0, 0}, {NAN, 1}), Error);
  EXPECT_THROW(c.move_to({INFINITY, 0}), Error);
  EXPECT_THROW(c.circle({0, 0}, -1), Error);
}

TEST(Canvas, WideLinesAreStrokedPolygons) {
  ImageRgba8 image(40, 24, kBlack);
  Canvas c(image.view());
  c.set_color(kRed);
  c.set_line_width(5);
  c.line({10, 10.5}, {30, 10.5});  // covers [10, 30) × [8, 13): centres of rows 8..12
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 40; ++x) {
      const bool inside = x >= 10 && x < 30 && y >= 8 && y <= 12;
      ASSERT_EQ(image(x, y), inside ? kRed : kBlack) << x << "," << y;
    }
  }
  c.set_line_cap(LineCap::kSquare);
  c.line({10, 20.5}, {30, 20.5});
  EXPECT_EQ(image(7, 20), kRed);  // extended by half the width, to x = 7.5
  EXPECT_EQ(image(6, 20), kBlack);
  EXPECT_THROW(c.set_line_width(0), Error);
  EXPECT_THROW(c.set_miter_limit(0.5), Error);
}

TEST(Canvas, DashedWideLines) {
  ImageRgba8 image(40, 8, kBlack);
  Canvas c(image.view());
  c.set_color(kRed);
  c.set_line_width(3);
  const int on_off[] = {4, 4};
  c.set_line_pattern(LinePattern::dashes(on_off));
  c.line({0, 4}, {40, 4});
  for (int x = 0; x < 40; ++x) EXPECT_EQ(image(x, 4), (x % 8 < 4) ? kRed : kBlack) << x;
}

// Slope compensation: a horizontal line covers √2 times less length per pixel than a diagonal
// one, so it is drawn at 1/√2 of the intensity (255/√2 ≈ 180).
TEST(Canvas, SlopeCompensationDimsAxisAlignedLines) {
  ImageRgba8 image(32, 32, kBlack);
  Canvas c(image.view());
  c.set_slope_compensation(true);
  c.line({2.5, 2.5}, {28.5, 2.5});
  c.line({2.5, 5.5}, {28.5, 31.5});
  EXPECT_EQ(image(10, 2).r, 180);
  EXPECT_EQ(image(10, 13).r, 255);
}

TEST(Canvas, AntialiasedFillsBlendByCoverage) {
  ImageRgba8 image(8, 4, kBlack);
  Canvas c(image.view());
  c.set_color(kRed);
  c.set_antialias(true);
  c.rect({1.5, 0}, {6.25, 4});
  EXPECT_EQ(image(1, 1).r, 128);  // half covered: 255·½ rounded
  EXPECT_EQ(image(3, 1).r, 255);
  EXPECT_EQ(image(6, 1).r, 64);  // a quarter
  EXPECT_EQ(image(0, 1), kBlack);
  // Supersampling 4×4 of the same edges, which lie on the subpixel grid, gives the same.
  ImageRgba8 ss(8, 4, kBlack);
  Canvas s(ss.view());
  s.set_color(kRed);
  s.set_antialias(Antialias{Antialias::Method::kSupersample, 4, SampleFilter::kBox});
  s.rect({1.5, 0}, {6.25, 4});
  EXPECT_EQ(ss(1, 1).r, 128);
  EXPECT_EQ(ss(6, 1).r, 64);
  EXPECT_THROW(s.set_antialias(Antialias{Antialias::Method::kSupersample, 0}), Error);
}

TEST(Canvas, TranslucentColoursBlend) {
  ImageRgba8 image(4, 4, kBlack);
  Canvas c(image.view());
  c.set_color({255, 0, 0, 128});
  c.rect({0, 0}, {4, 4});
  EXPECT_EQ(image(1, 1), (Rgba8{128, 0, 0, 255}));
}

}  // namespace
}  // namespace facet::raster
