// GLUT's two stroke fonts, GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN: glutStrokeCharacter,
// glutStrokeString, glutStrokeWidth(f), glutStrokeLength(f) and glutStrokeHeight, with GLUT's
// metrics — capitals 100 units tall, the tallest marks 119.05, descenders 33.33 below the
// baseline, a line 152.38 (glutStrokeHeight), and each character's advance freeglut's (the
// Roman font's its own, the Mono Roman's all 104.76). A character is drawn as freeglut draws
// one: a GL_LINE_STRIP for each of its strokes (with GLUT_STROKE_FONT_DRAW_JOIN_DOTS, a point at
// each vertex too), then glTranslatef by its advance.
//
// The glyphs are Facet's own single-stroke letters, on a grid of 100/21 units (capitals 21
// high, the x-height 14, ascenders to 25, descenders to −7): each a list of strokes separated
// by `|`, each stroke points `x,y` and arcs `(cx,cy,rx,ry,a0,a1)` — an ellipse's points from
// a0 to a1 degrees (anticlockwise where a1 > a0), every 15° or less. A glyph is centred in its
// advance, and narrowed to fit it where it is wider.
#include <GL/freeglut.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "entry.hpp"
#include "facet/glut/stroke_font.hpp"

extern "C" {
// The fonts' names: only their addresses mean anything.
void* glutStrokeRoman = nullptr;
void* glutStrokeMonoRoman = nullptr;
}

namespace facet::glut {
namespace {

// Characters 32 to 126; 127 (DEL) has an advance and no strokes.
constexpr std::array<std::string_view, 95> kGlyphs = {
    "",                                                                                // space
    "2,21 2,7 | 2,1 2,0",                                                              // !
    "1,21 1,15 | 7,21 7,15",                                                           // "
    "5,24 3,-4 | 11,24 9,-4 | 2,14 13,14 | 1,6 12,6",                                  // #
    "7,25 7,-4 | (7,15.75,6,5.25,30,270) (7,5.25,6,5.25,90,-150)",                     // $
    "15,21 1,0 | (4.5,17,3.5,4,0,360) | (11.5,4,3.5,4,0,360)",                         // %
    "16,0 5,13 4,16 5,19 7,21 9,20 10,18 9,15 2,7 1,4 2,1 5,0 8,0 11,2 14,7 15,9",     // &
    "2,21 2,15",                                                                       // '
    "(8,9,6,17,110,250)",                                                              // (
    "(1,9,6,17,70,-70)",                                                               // )
    "5,21 5,9 | 0,18 10,12 | 10,18 0,12",                                              // *
    "9,18 9,0 | 0,9 18,9",                                                             // +
    "2,1 2,0 1,-4",                                                                    // ,
    "0,9 18,9",                                                                        // -
    "2,1 2,0",                                                                         // .
    "16,25 0,-7",                                                                      // /
    "(6,10.5,6,10.5,0,360)",                                                           // 0
    "3,17 6,21 6,0",                                                                   // 1
    "(6,15,6,6,160,-30) 0,0 12,0",                                                     // 2
    "(6,16,5.5,5,150,-90) (6,5.5,6,5.5,90,-150)",                                      // 3
    "9,0 9,21 0,6 13,6",                                                               // 4
    "11,21 2,21 1,12 (6,6.5,6,6.5,130,-150)",                                          // 5
    "(6.5,10,6.5,11,60,200) (6.5,6,6,6,200,560)",                                      // 6
    "0,21 12,21 4,0",                                                                  // 7
    "(6,16,5,5,270,630) (6,5.5,6,5.5,90,450)",                                         // 8
    "(5.5,11,6.5,11,240,380) (5.5,15,6,6,20,380)",                                     // 9
    "2,14 2,13 | 2,1 2,0",                                                             // :
    "2,14 2,13 | 2,1 2,0 1,-4",                                                        // ;
    "16,18 0,9 16,0",                                                                  // <
    "0,12 18,12 | 0,6 18,6",                                                           // =
    "0,18 16,9 0,0",                                                                   // >
    "(6,15.5,6,5.5,160,-60) 6,8 6,6 | 6,1 6,0",                                        // ?
    "(8,9.5,3,4,0,360) | 11,13.5 11,7 (12.75,7,1.75,2,180,360) (8,9.5,7.5,10,0,320)",  // @
    "0,0 8,21 16,0 | 3,7 13,7",                                                        // A
    "0,0 0,21 9,21 (9,16,4.5,5,90,-90) 0,11 | 9,11 (9.5,5.5,5.5,5.5,90,-90) 0,0",      // B
    "(9,10.5,9,10.5,45,315)",                                                          // C
    "0,0 0,21 7,21 (7,10.5,9,10.5,90,-90) 0,0",                                        // D
    "14,21 0,21 0,0 14,0 | 0,11 9,11",                                                 // E
    "14,21 0,21 0,0 | 0,11 9,11",                                                      // F
    "(9,10.5,9,10.5,45,345) 18,8 11,8",                                                // G
    "0,0 0,21 | 16,0 16,21 | 0,11 16,11",                                              // H
    "0,0 0,21",                                                                        // I
    "10,21 10,5 (5,5,5,5,0,-180)",                                                     // J
    "0,0 0,21 | 15,21 0,7 | 5,12 15,0",                                                // K
    "0,21 0,0 13,0",                                                                   // L
    "0,0 0,21 9,0 18,21 18,0",                                                         // M
    "0,0 0,21 16,0 16,21",                                                             // N
    "(9,10.5,9,10.5,0,360)",                                                           // O
    "0,0 0,21 9,21 (9,15.5,5.5,5.5,90,-90) 0,10",                                      // P
    "(9,10.5,9,10.5,0,360) | 11,5 17,-1",                                              // Q
    "0,0 0,21 9,21 (9,16,5,5,90,-90) 0,11 | 8,11 15,0",                                // R
    "(7.5,15.75,6.5,5.25,30,270) (7.5,5.25,7,5.25,90,-150)",                           // S
    "0,21 14,21 | 7,21 7,0",                                                           // T
    "0,21 0,7 (8,7,8,7,180,360) 16,21",                                                // U
    "0,21 8,0 16,21",                                                                  // V
    "0,21 5,0 10,15 15,0 20,21",                                                       // W
    "0,21 14,0 | 14,21 0,0",                                                           // X
    "0,21 7,11 14,21 | 7,11 7,0",                                                      // Y
    "0,21 14,21 0,0 14,0",                                                             // Z
    "6,25 0,25 0,-7 6,-7",                                                             // [
    "0,25 16,-7",                                                                      // backslash
    "0,25 6,25 6,-7 0,-7",                                                             // ]
    "0,15 8,21 16,15",                                                                 // ^
    "0,-5 20,-5",                                                                      // _
    "0,21 4,16",                                                                       // `
    "(6,7,6,7,0,360) | 12,14 12,0",                                                    // a
    "0,21 0,0 | (6,7,6,7,0,360)",                                                      // b
    "(6,7,6,7,40,320)",                                                                // c
    "12,21 12,0 | (6,7,6,7,0,360)",                                                    // d
    "0,7 12,7 (6,7,6,7,0,320)",                                                        // e
    "9,20 (6.5,18,3,3,40,180) 3.5,0 | 0,14 8,14",                                      // f
    "12,14 12,-2 (6,-2,6,5,0,-180) | (6,7,6,7,0,360)",                                 // g
    "0,21 0,0 | 0,8 (6,8,6,6,180,0) 12,0",                                             // h
    "1,14 1,0 | 1,21 1,20",                                                            // i
    "4,14 4,-4 (1.5,-4,2.5,3,0,-120) | 4,21 4,20",                                     // j
    "0,21 0,0 | 11,14 0,4 | 4,8 12,0",                                                 // k
    "1,21 1,0",                                                                        // l
    "0,14 0,0 | 0,9 (5,9,5,5,180,0) 10,0 | 10,9 (15,9,5,5,180,0) 20,0",                // m
    "0,14 0,0 | 0,8 (6,8,6,6,180,0) 12,0",                                             // n
    "(6,7,6,7,0,360)",                                                                 // o
    "0,14 0,-7 | (6,7,6,7,0,360)",                                                     // p
    "12,14 12,-7 | (6,7,6,7,0,360)",                                                   // q
    "0,14 0,0 | 0,8 (5.5,8,5.5,6,180,45)",                                             // r
    "(5.5,10.5,5,3.5,20,270) (5.5,3.5,5.5,3.5,90,-150)",                               // s
    "3,21 3,3 (6,3,3,3,180,300) | 0,14 7,14",                                          // t
    "0,14 0,6 (6,6,6,6,180,360) | 12,14 12,0",                                         // u
    "0,14 6,0 12,14",                                                                  // v
    "0,14 4,0 8,12 12,0 16,14",                                                        // w
    "0,14 11,0 | 11,14 0,0",                                                           // x
    "0,14 6,0 | 12,14 6,0 3,-6 1,-7",                                                  // y
    "0,14 11,14 0,0 11,0",                                                             // z
    "6,25 4,24 3,22 3,13 0,9 3,5 3,-4 4,-6 6,-7",                                      // {
    "1,25 1,-7",                                                                       // |
    "0,25 2,24 3,22 3,13 6,9 3,5 3,-4 2,-6 0,-7",                                      // }
    "0,8 2,10 5,10 9,8 12,8 14,10",                                                    // ~
};

// freeglut's advances for the Roman font, characters 32 to 127.
constexpr std::array<float, 96> kRomanAdvances = {
    104.762001f, 26.6238003f, 51.4351997f, 79.4886017f, 76.2067032f, 96.5743027f, 101.758003f,
    13.6199999f, 47.1733017f, 47.5332985f, 59.4389992f, 97.254303f,  26.0638008f, 100.753998f,
    26.4838009f, 82.1066971f, 77.0667038f, 66.5295029f, 77.646698f,  77.0466995f, 80.168602f,
    77.6866989f, 73.8048019f, 77.2266998f, 77.6667023f, 74.0647964f, 26.2238007f, 26.3038006f,
    81.6104965f, 97.254303f,  81.6104965f, 73.9029007f, 74.3647995f, 80.4905014f, 83.6267014f,
    84.4886017f, 85.2866974f, 78.1847992f, 78.7447968f, 89.7686005f, 89.0867004f, 21.2999992f,
    59.9990005f, 79.3266983f, 71.3228989f, 97.2105026f, 88.8067017f, 88.8304977f, 85.6667023f,
    88.0904999f, 82.3666992f, 80.8266983f, 71.946701f,  89.486702f,  81.6104965f, 100.517998f,
    72.3666992f, 79.6504974f, 73.7466965f, 46.1133003f, 78.2067032f, 46.3932991f, 90.2304993f,
    104.061996f, 83.5714035f, 66.6028976f, 70.4628983f, 68.9228973f, 70.2629013f, 68.5229034f,
    38.655201f,  70.9829025f, 71.0210037f, 28.8638f,    36.2313995f, 62.5209999f, 19.3400002f,
    123.961998f, 70.8809967f, 71.7447968f, 70.8029022f, 70.742897f,  49.4952011f, 62.3209991f,
    39.3152008f, 71.1610031f, 60.6029015f, 80.4905014f, 56.401001f,  66.0647964f, 61.8209991f,
    41.6295013f, 23.7800007f, 41.4695015f, 91.2742996f, 66.6667023f,
};
constexpr float kMonoAdvance = 104.762001f;
constexpr float kLineHeight = 152.380997f;  // glutStrokeHeight: 119.05 above, 33.33 below
constexpr double kGridUnit = 100.0 / 21.0;  // capitals are 21 grid units, 100 font units

using Point = std::array<double, 2>;

// A glyph's strokes in grid units; nullopt for text that is not the notation.
std::optional<std::vector<std::vector<Point>>> parse(std::string_view text) {
  std::vector<std::vector<Point>> strokes(1);
  std::size_t i = 0;
  auto skip_spaces = [&] {
    while (i < text.size() && text[i] == ' ') ++i;
  };
  auto number = [&](double& v) {
    skip_spaces();
    std::size_t used = 0;
    const std::string s(text.substr(i));
    try {
      v = std::stod(s, &used);
    } catch (...) {
      return false;
    }
    i += used;
    skip_spaces();
    return true;
  };
  auto expect = [&](char c) {
    skip_spaces();
    if (i >= text.size() || text[i] != c) return false;
    ++i;
    return true;
  };
  for (skip_spaces(); i < text.size(); skip_spaces()) {
    if (text[i] == '|') {
      ++i;
      strokes.emplace_back();
    } else if (text[i] == '(') {
      ++i;
      std::array<double, 6> a{};
      for (std::size_t k = 0; k < 6; ++k) {
        if (!number(a[k]) || !expect(k < 5 ? ',' : ')')) return std::nullopt;
      }
      const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(a[5] - a[4]) / 15)));
      for (int s = 0; s <= steps; ++s) {
        const double t = (a[4] + (a[5] - a[4]) * s / steps) * std::numbers::pi / 180;
        strokes.back().push_back({a[0] + a[2] * std::cos(t), a[1] + a[3] * std::sin(t)});
      }
    } else {
      Point p{};
      if (!number(p[0]) || !expect(',') || !number(p[1])) return std::nullopt;
      strokes.back().push_back(p);
    }
  }
  std::erase_if(strokes, [](const std::vector<Point>& s) { return s.empty(); });
  return strokes;
}

StrokeFont build(bool mono) {
  StrokeFont font;
  font.line_height = kLineHeight;
  for (int c = 32; c < 128; ++c) {
    StrokeGlyph& g = font.glyphs[static_cast<std::size_t>(c)];
    g.advance = mono ? kMonoAdvance : kRomanAdvances[static_cast<std::size_t>(c - 32)];
    if (c == 127) continue;
    const auto strokes = parse(kGlyphs[static_cast<std::size_t>(c - 32)]);
    if (!strokes) continue;  // (the stroke font test parses every glyph)
    double lo = 1e9, hi = -1e9;
    for (const auto& s : *strokes) {
      for (const Point& p : s) {
        lo = std::min(lo, p[0]);
        hi = std::max(hi, p[0]);
      }
    }
    // Centred, and narrowed to fit within a unit of each side.
    const double room = g.advance / kGridUnit - 2;
    const double squeeze = hi - lo > room && hi > lo ? room / (hi - lo) : 1.0;
    const double left = (g.advance / kGridUnit - (hi - lo) * squeeze) / 2;
    for (const auto& s : *strokes) {
      std::vector<StrokeVertex>& out = g.strokes.emplace_back();
      for (const Point& p : s) {
        out.push_back({static_cast<float>((left + (p[0] - lo) * squeeze) * kGridUnit),
                       static_cast<float>(p[1] * kGridUnit)});
      }
    }
  }
  return font;
}

}  // namespace

const StrokeFont& stroke_font(StrokeFontName name) {
  static const StrokeFont roman = build(false), mono = build(true);
  return name == StrokeFontName::kMonoRoman ? mono : roman;
}

bool stroke_glyphs_parse() {
  for (std::string_view g : kGlyphs) {
    if (!parse(g)) return false;
  }
  return true;
}

}  // namespace facet::glut

namespace glut = facet::glut;

namespace {

// The font `id` names, or freeglut's warning (naming `function`) and none.
const glut::StrokeFont* font(void* id, const char* function) {
  if (id == &glutStrokeRoman) return &glut::stroke_font(glut::StrokeFontName::kRoman);
  if (id == &glutStrokeMonoRoman) return &glut::stroke_font(glut::StrokeFontName::kMonoRoman);
  glut::entry::unknown_font(function, id, "stroke", "bitmap");
  return nullptr;
}

void draw_strokes(const glut::StrokeGlyph& g, bool join_dots) {
  for (const std::vector<glut::StrokeVertex>& s : g.strokes) {
    glBegin(GL_LINE_STRIP);
    for (const glut::StrokeVertex& v : s) glVertex2f(v.x, v.y);
    glEnd();
    if (join_dots) {
      glBegin(GL_POINTS);
      for (const glut::StrokeVertex& v : s) glVertex2f(v.x, v.y);
      glEnd();
    }
  }
}

const glut::StrokeGlyph* glyph(const glut::StrokeFont& f, int c) {
  if (c < 0 || c >= static_cast<int>(f.glyphs.size())) return nullptr;
  const glut::StrokeGlyph& g = f.glyphs[static_cast<std::size_t>(c)];
  return g.advance > 0 ? &g : nullptr;
}

}  // namespace

extern "C" {

void glutStrokeCharacter(void* font_id, int character) {
  const glut::Runtime& r = glut::entry::initialized("glutStrokeCharacter");
  const glut::StrokeFont* f = font(font_id, "glutStrokeCharacter");
  if (f == nullptr) return;
  const glut::StrokeGlyph* g = glyph(*f, character);
  if (g == nullptr) return;
  draw_strokes(*g, r.stroke_join_dots);
  glTranslatef(g->advance, 0.0f, 0.0f);
}

// A newline moves back to where the line began and one line down.
void glutStrokeString(void* font_id, const unsigned char* string) {
  glut::entry::initialized("glutStrokeString");
  const glut::StrokeFont* f = font(font_id, "glutStrokeString");
  if (f == nullptr || string == nullptr) return;
  float length = 0.0f;
  for (; *string != '\0'; ++string) {
    if (*string == '\n') {
      glTranslatef(-length, -f->line_height, 0.0f);
      length = 0.0f;
    } else if (const glut::StrokeGlyph* g = glyph(*f, *string)) {
      draw_strokes(*g, false);
      length += g->advance;
      glTranslatef(g->advance, 0.0f, 0.0f);
    }
  }
}

GLfloat glutStrokeWidthf(void* font_id, int character) {
  glut::entry::initialized("glutStrokeWidth");
  const glut::StrokeFont* f = font(font_id, "glutStrokeWidth");
  if (f == nullptr) return 0;
  const glut::StrokeGlyph* g = glyph(*f, character);
  return g != nullptr ? g->advance : 0.0f;
}

int glutStrokeWidth(void* font_id, int character) {
  return static_cast<int>(glutStrokeWidthf(font_id, character) + 0.5f);
}

// The longest line's length.
GLfloat glutStrokeLengthf(void* font_id, const unsigned char* string) {
  glut::entry::initialized("glutStrokeLength");
  const glut::StrokeFont* f = font(font_id, "glutStrokeLength");
  if (f == nullptr || string == nullptr) return 0;
  float longest = 0.0f, line = 0.0f;
  for (; *string != '\0'; ++string) {
    if (*string == '\n') {
      longest = std::max(longest, line);
      line = 0.0f;
    } else if (const glut::StrokeGlyph* g = glyph(*f, *string)) {
      line += g->advance;
    }
  }
  return std::max(longest, line);
}

int glutStrokeLength(void* font_id, const unsigned char* string) {
  return static_cast<int>(glutStrokeLengthf(font_id, string) + 0.5f);
}

GLfloat glutStrokeHeight(void* font_id) {
  glut::entry::initialized("glutStrokeHeight");
  const glut::StrokeFont* f = font(font_id, "glutStrokeHeight");
  return f != nullptr ? f->line_height : 0.0f;
}

}  // extern "C"
