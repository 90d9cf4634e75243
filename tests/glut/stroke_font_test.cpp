// GLUT's stroke fonts as data (glut/stroke_font.hpp): every glyph's description well formed,
// every printable character but the space drawn, each inside its advance and between the
// descenders' depth and the tallest marks' height. (Their metrics against freeglut's, and the
// bitmap fonts', are glut_programs_test.cpp's.)
#include <gtest/gtest.h>

#include <algorithm>

#include "facet/glut/stroke_font.hpp"

namespace facet::glut {
namespace {

TEST(GlutStrokeFonts, EveryGlyphIsWellFormedAndInsideItsCell) {
  EXPECT_TRUE(stroke_glyphs_parse());
  for (const StrokeFontName name : {StrokeFontName::kRoman, StrokeFontName::kMonoRoman}) {
    const StrokeFont& font = stroke_font(name);
    EXPECT_FLOAT_EQ(font.line_height, 152.381f);
    for (int c = 0; c < 128; ++c) {
      SCOPED_TRACE(c);
      const StrokeGlyph& g = font.glyphs[static_cast<std::size_t>(c)];
      if (c < 32) {
        EXPECT_EQ(g.advance, 0.0f);
        continue;
      }
      EXPECT_GT(g.advance, 0.0f);
      if (name == StrokeFontName::kMonoRoman) {
        EXPECT_FLOAT_EQ(g.advance, 104.762f);
      }
      EXPECT_EQ(g.strokes.empty(), c == ' ' || c == 127);
      for (const auto& stroke : g.strokes) {
        EXPECT_GE(stroke.size(), 2u);
        for (const StrokeVertex& v : stroke) {
          EXPECT_GE(v.x, 0.0f);
          EXPECT_LE(v.x, g.advance);
          EXPECT_GE(v.y, -33.34f);
          EXPECT_LE(v.y, 119.06f);
        }
      }
    }
  }
  // Capitals are 100 units tall.
  float top = 0;
  for (const auto& stroke : stroke_font(StrokeFontName::kRoman).glyphs['H'].strokes) {
    for (const StrokeVertex& v : stroke) top = std::max(top, v.y);
  }
  EXPECT_FLOAT_EQ(top, 100.0f);
}

}  // namespace
}  // namespace facet::glut
