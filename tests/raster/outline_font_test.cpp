#include "facet/raster/outline_font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/area_coverage.hpp"
#include "facet/raster/text.hpp"
#include "raster/coverage_grid.hpp"
#include "support/temp_dir.hpp"

namespace facet::raster {
namespace {

std::unique_ptr<OutlineFont> dejavu() {
  const std::string path = default_font_path();
  if (path.empty()) {
    ADD_FAILURE()
        << "no outline font: install fonts-dejavu-core (scripts/deps.sh) or set FACET_FONT";
    return nullptr;
  }
  return OutlineFont::load(path);
}

TEST(OutlineFont, LoadsMetricsAndGlyphs) {
  const auto font = dejavu();
  ASSERT_TRUE(font);
  EXPECT_EQ(font->family(), "DejaVu Sans");
  EXPECT_EQ(font->metrics().cap_height, 1493);  // DejaVu Sans: 2048 units per em
  EXPECT_GT(font->metrics().ascent, font->metrics().cap_height);
  EXPECT_GT(font->metrics().descent, 0);
  EXPECT_EQ(font->glyph('O').outline.contours().size(), 2u);  // outer and inner
  EXPECT_GT(font->glyph('W').advance, font->glyph('i').advance);
  EXPECT_EQ(&font->glyph('O'), &font->glyph('O'));  // cached
}

TEST(OutlineFont, ReportsUnreadableFiles) {
  EXPECT_THROW(OutlineFont::load("no/such/font.ttf"), Error);
  const facet::testing::TempDir dir;
  const std::string junk = dir.write("junk.ttf", "not a font");
  try {
    OutlineFont::load(junk);
    FAIL() << "loaded junk";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.ttf"), std::string::npos);
  }
}

// FreeType's own smooth rasterizer computes the same cell coverage on the unhinted outline, so
// rendering a glyph both ways agrees up to the flattening: Facet's is within 1/2000 em (0.03 px
// here), FreeType's stops bisecting a conic once |p0 − 2p1 + p2| < 1/4 px, a deviation of up to
// 1/16 px (16 levels), and it rounds the outline to 1/64 px. Hence max ≤ 20 levels, mean ≤ 1.
TEST(OutlineFont, GlyphsMatchFreeTypesRasterizer) {
  const auto font = dejavu();
  ASSERT_TRUE(font);
  FT_Library library;
  ASSERT_EQ(FT_Init_FreeType(&library), 0);
  FT_Face face;
  ASSERT_EQ(FT_New_Face(library, default_font_path().c_str(), 0, &face), 0);
  const int pixels_per_em = 64;
  FT_Set_Pixel_Sizes(face, 0, pixels_per_em);
  for (char32_t c : U"Rag&@%") {
    if (c == 0) break;
    ASSERT_EQ(FT_Load_Char(face, c, FT_LOAD_NO_HINTING | FT_LOAD_RENDER), 0);
    const FT_Bitmap& bitmap = face->glyph->bitmap;
    const int left = face->glyph->bitmap_left, top = face->glyph->bitmap_top;
    const int w = static_cast<int>(bitmap.width), h = static_cast<int>(bitmap.rows);
    // The same glyph in Facet: font units scaled to pixels, the bitmap's top-left at (0, h).
    const double s = double(pixels_per_em) / face->units_per_EM;
    const Path outline =
        font->glyph(c).outline.transformed(glm::dmat3(s, 0, 0, 0, s, 0, -left, h - top, 1));
    testing::CoverageGrid ours(w, h);
    fill_area_coverage(outline, FillRule::kNonZero, w, h, ours.sink());
    int worst = 0;
    double sum = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const int theirs = bitmap.buffer[(h - 1 - y) * bitmap.pitch + x];
        const int mine = static_cast<int>(ours(x, y) * 255 + 0.5f);
        worst = std::max(worst, std::abs(theirs - mine));
        sum += std::abs(theirs - mine);
      }
    }
    EXPECT_LE(worst, 20) << char(c);
    EXPECT_LE(sum / (w * h), 1.0) << char(c);
  }
  FT_Done_Face(face);
  FT_Done_FreeType(library);
}

TEST(OutlineFont, TextHeightIsTheCapHeight) {
  const auto font = dejavu();
  ASSERT_TRUE(font);
  const Bounds b = layout_text(*font, "H", {0, 0}, {.height = 100}).bounds();
  EXPECT_NEAR(b.min.y, 0, 1e-9);
  EXPECT_NEAR(b.max.y, 100, 1e-9);
}

}  // namespace
}  // namespace facet::raster
