// GLUT's bitmap fonts: glutBitmapCharacter, glutBitmapString, glutBitmapWidth,
// glutBitmapLength and glutBitmapHeight over the seven fonts of bitmap_font_metrics.hpp, whose
// glyphs bitmap_font_generator.cpp draws at build time. A character is one glBitmap of its
// advance's width and the font's height, its origin `descent` rows up, moving the raster
// position on by the advance; the pixel-store state is set for the glyph's rows and put back
// (glPushClientAttrib), as in freeglut. A font is named by the address of its data symbol
// (GLUT_BITMAP_8_BY_13 is &glutBitmap8By13); another pointer is freeglut's warning and nothing
// drawn.
#include <GL/freeglut.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "bitmap_font_glyphs.hpp"
#include "bitmap_font_metrics.hpp"
#include "entry.hpp"

namespace facet::glut::detail {
extern const std::uint8_t kBitmapGlyphBytes[];
extern const std::uint32_t kBitmapGlyphOffsets[7][256];
}  // namespace facet::glut::detail

extern "C" {
// The fonts' names: only their addresses mean anything.
void* glutBitmap8By13 = nullptr;
void* glutBitmap9By15 = nullptr;
void* glutBitmapTimesRoman10 = nullptr;
void* glutBitmapTimesRoman24 = nullptr;
void* glutBitmapHelvetica10 = nullptr;
void* glutBitmapHelvetica12 = nullptr;
void* glutBitmapHelvetica18 = nullptr;
}

namespace glut = facet::glut;

namespace facet::glut {

int bitmap_font_index(const void* id) noexcept {
  const void* const ids[] = {&glutBitmap8By13,        &glutBitmap9By15,
                             &glutBitmapTimesRoman10, &glutBitmapTimesRoman24,
                             &glutBitmapHelvetica10,  &glutBitmapHelvetica12,
                             &glutBitmapHelvetica18};
  for (int i = 0; i < 7; ++i) {
    if (id == ids[i]) return i;
  }
  return -1;
}

const std::uint8_t* bitmap_glyph_rows(int index, unsigned char c) noexcept {
  return detail::kBitmapGlyphBytes +
         detail::kBitmapGlyphOffsets[static_cast<std::size_t>(index)][c];
}

}  // namespace facet::glut

namespace {

struct Font {
  int index;
  const glut::BitmapFontMetrics& metrics;

  int width(unsigned char c) const { return metrics.widths[c]; }
  const std::uint8_t* rows(unsigned char c) const { return glut::bitmap_glyph_rows(index, c); }
};

// The font `id` names, or freeglut's warning (naming `function`) and none.
std::optional<Font> font(void* id, const char* function) {
  if (const int i = glut::bitmap_font_index(id); i >= 0)
    return Font{i, glut::kBitmapFontMetrics[static_cast<std::size_t>(i)]};
  glut::entry::unknown_font(function, id, "bitmap", "stroke");
  return std::nullopt;
}

// glBitmap's reading of the glyphs' rows: bytes in order, the high bit first, rows packed.
class GlyphPixelStore {
 public:
  GlyphPixelStore() {
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~GlyphPixelStore() { glPopClientAttrib(); }
  GlyphPixelStore(const GlyphPixelStore&) = delete;
  GlyphPixelStore& operator=(const GlyphPixelStore&) = delete;
};

void draw(const Font& f, unsigned char c) {
  const int w = f.width(c);
  glBitmap(w, f.metrics.height, 0.0f, static_cast<GLfloat>(f.metrics.descent),
           static_cast<GLfloat>(w), 0.0f, f.rows(c));
}

}  // namespace

extern "C" {

void glutBitmapCharacter(void* font_id, int character) {
  glut::entry::initialized("glutBitmapCharacter");
  const std::optional<Font> f = font(font_id, "glutBitmapCharacter");
  if (!f || character < 1 || character > 255) return;
  const GlyphPixelStore store;
  draw(*f, static_cast<unsigned char>(character));
}

// A newline takes the raster position back to where the line began and one line down.
void glutBitmapString(void* font_id, const unsigned char* string) {
  glut::entry::initialized("glutBitmapString");
  const std::optional<Font> f = font(font_id, "glutBitmapString");
  if (!f || string == nullptr || *string == '\0') return;
  const GlyphPixelStore store;
  float x = 0.0f;
  for (; *string != '\0'; ++string) {
    if (*string == '\n') {
      glBitmap(0, 0, 0.0f, 0.0f, -x, -static_cast<float>(f->metrics.height), nullptr);
      x = 0.0f;
    } else {
      draw(*f, *string);
      x += static_cast<float>(f->width(*string));
    }
  }
}

int glutBitmapWidth(void* font_id, int character) {
  glut::entry::initialized("glutBitmapWidth");
  if (character < 1 || character > 255) return 0;
  const std::optional<Font> f = font(font_id, "glutBitmapWidth");
  return f ? f->width(static_cast<unsigned char>(character)) : 0;
}

// The longest line's width.
int glutBitmapLength(void* font_id, const unsigned char* string) {
  glut::entry::initialized("glutBitmapLength");
  const std::optional<Font> f = font(font_id, "glutBitmapLength");
  if (!f || string == nullptr) return 0;
  int longest = 0, line = 0;
  for (; *string != '\0'; ++string) {
    if (*string == '\n') {
      longest = std::max(longest, line);
      line = 0;
    } else {
      line += f->width(*string);
    }
  }
  return std::max(longest, line);
}

int glutBitmapHeight(void* font_id) {
  glut::entry::initialized("glutBitmapHeight");
  const std::optional<Font> f = font(font_id, "glutBitmapHeight");
  return f ? f->metrics.height : 0;
}

}  // extern "C"
