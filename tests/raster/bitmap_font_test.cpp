#include "facet/raster/bitmap_font.hpp"

#include <bit>

#include <gtest/gtest.h>

#include "facet/raster/area_coverage.hpp"
#include "facet/raster/canvas.hpp"
#include "raster/coverage_grid.hpp"

namespace facet::raster {
namespace {

double area(const Path& path) {
  // Move the glyph up by the descent so that all of it lies on the canvas.
  const Path placed = path.transformed(glm::dmat3(1, 0, 0, 0, 1, 0, 1, 3, 1));
  testing::CoverageGrid grid(16, 16);
  fill_area_coverage(placed, FillRule::kNonZero, 16, 16, grid.sink());
  return grid.total();
}

// Each outline is exactly the union of its lit pixels.
TEST(BitmapFont, OutlinesCoverTheLitPixels) {
  const BitmapFont& font = BitmapFont::builtin();
  for (char32_t c = 0x20; c < 0x7F; ++c) {
    int lit = 0;
    for (std::uint8_t row : BitmapFont::rows(c)) lit += std::popcount(row);
    EXPECT_NEAR(area(font.glyph(c).outline), lit, 1e-4) << char(c);
    EXPECT_EQ(font.glyph(c).advance, 6);
  }
}

TEST(BitmapFont, CapitalsStandOnTheBaselineAndDescendersGoBelow) {
  const BitmapFont& font = BitmapFont::builtin();
  const Bounds h = font.glyph('H').outline.bounds();
  EXPECT_EQ(h.min, glm::dvec2(0, 0));
  EXPECT_EQ(h.max, glm::dvec2(5, 7));
  EXPECT_EQ(font.glyph('g').outline.bounds().min.y, -2);
  EXPECT_EQ(font.glyph('x').outline.bounds().max.y, 5);  // the x-height
  EXPECT_EQ(font.metrics().cap_height, 7);
  EXPECT_EQ(font.metrics().descent, 2);
}

TEST(BitmapFont, CharactersOutsideAsciiGetABox) {
  const auto box = BitmapFont::rows(U'é');
  EXPECT_EQ(box[0], 0x1F);
  EXPECT_EQ(box[3], 0x11);
  EXPECT_EQ(&BitmapFont::builtin().glyph(U'é'), &BitmapFont::builtin().glyph(0x7F));
}

// At height 7 a font unit is a pixel: drawn at an integer origin without antialiasing, the
// glyph's pixels are its matrix.
TEST(BitmapFont, UnitScaleReproducesTheMatrix) {
  ImageRgba8 image(8, 12, Rgba8{0, 0, 0, 255});
  Canvas canvas(image.view());
  canvas.text(BitmapFont::builtin(), "g", {1, 3}, TextStyle{.height = 7});
  const auto rows = BitmapFont::rows('g');
  for (int r = 0; r < BitmapFont::kRows; ++r) {
    for (int x = 0; x < 5; ++x) {
      const bool lit = rows[static_cast<std::size_t>(r)] & (0x10 >> x);
      EXPECT_EQ(image(1 + x, 3 + 6 - r).r, lit ? 255 : 0) << "row " << r << " column " << x;
    }
  }
}

}  // namespace
}  // namespace facet::raster
