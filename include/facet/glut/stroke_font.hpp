// GLUT's stroke fonts as data (stroke_fonts.cpp): each character's strokes — polylines in font
// units, the baseline at y = 0, capitals 100 tall — and its advance.
#pragma once

#include <array>
#include <vector>

namespace facet::glut {

struct StrokeVertex {
  float x, y;
};

struct StrokeGlyph {
  std::vector<std::vector<StrokeVertex>> strokes;  // each drawn as one GL_LINE_STRIP
  float advance = 0;                               // 0: no such character
};

struct StrokeFont {
  float line_height = 0;  // glutStrokeHeight
  std::array<StrokeGlyph, 128> glyphs;
};

enum class StrokeFontName { kRoman, kMonoRoman };

const StrokeFont& stroke_font(StrokeFontName name);
// Whether every glyph's description is well formed (for the tests: one that is not has no
// strokes).
bool stroke_glyphs_parse();

}  // namespace facet::glut
