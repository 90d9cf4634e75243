// Reading glyph outlines with FreeType and flattening their curves.
#include "facet/raster/outline_font.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <unordered_map>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_TRUETYPE_TABLES_H

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::raster {

struct OutlineFont::State {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  FontMetrics metrics;
  std::string family;
  double tolerance = 1;  // flattening tolerance, font units
  mutable std::mutex mutex;
  mutable std::unordered_map<char32_t, Glyph> glyphs;

  ~State() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

namespace {

// Collects an outline as contours, flattening each Bézier piece into n chords, n chosen from
// the control polygon's deviation from a line: a curve whose second differences have size d
// stays within d·(1/n)²/4… of its chords, so n = ⌈√(d / tolerance)⌉ (up to a constant).
struct Flattener {
  Path path;
  glm::dvec2 current{0, 0};
  double tolerance = 1;

  static glm::dvec2 point(const FT_Vector* v) { return {double(v->x), double(v->y)}; }

  int pieces(double deviation) const {
    return std::clamp(static_cast<int>(std::ceil(std::sqrt(deviation / tolerance))), 1, 64);
  }

  void quadratic(glm::dvec2 c, glm::dvec2 end) {
    const glm::dvec2 p0 = current;
    const int n = pieces(glm::length(p0 - 2.0 * c + end) / 4);
    for (int i = 1; i <= n; ++i) {
      const double t = double(i) / n, s = 1 - t;
      path.line_to(s * s * p0 + 2 * s * t * c + t * t * end);
    }
    current = end;
  }

  void cubic(glm::dvec2 c1, glm::dvec2 c2, glm::dvec2 end) {
    const glm::dvec2 p0 = current;
    const double d = std::max(glm::length(p0 - 2.0 * c1 + c2), glm::length(c1 - 2.0 * c2 + end));
    const int n = pieces(0.75 * d);
    for (int i = 1; i <= n; ++i) {
      const double t = double(i) / n, s = 1 - t;
      path.line_to(s * s * s * p0 + 3 * s * s * t * c1 + 3 * s * t * t * c2 + t * t * t * end);
    }
    current = end;
  }
};

int move_to(const FT_Vector* to, void* user) {
  auto* f = static_cast<Flattener*>(user);
  f->current = Flattener::point(to);
  f->path.move_to(f->current);
  return 0;
}
int line_to(const FT_Vector* to, void* user) {
  auto* f = static_cast<Flattener*>(user);
  f->current = Flattener::point(to);
  f->path.line_to(f->current);
  return 0;
}
int conic_to(const FT_Vector* c, const FT_Vector* to, void* user) {
  static_cast<Flattener*>(user)->quadratic(Flattener::point(c), Flattener::point(to));
  return 0;
}
int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  static_cast<Flattener*>(user)->cubic(Flattener::point(c1), Flattener::point(c2),
                                       Flattener::point(to));
  return 0;
}

}  // namespace

OutlineFont::OutlineFont(std::unique_ptr<State> state) : state_(std::move(state)) {}
OutlineFont::~OutlineFont() = default;

std::unique_ptr<OutlineFont> OutlineFont::load(const std::string& path) {
  auto state = std::make_unique<State>();
  if (FT_Init_FreeType(&state->library) != 0)
    throw Error(ErrorKind::kIo, "font: FreeType failed to start");
  if (FT_New_Face(state->library, path.c_str(), 0, &state->face) != 0) {
    throw Error(ErrorKind::kIo, str_cat(path, ": cannot read as a font"));
  }
  FT_Face face = state->face;
  if (!FT_IS_SCALABLE(face)) throw Error(ErrorKind::kIo, str_cat(path, ": not an outline font"));
  FT_Select_Charmap(face, FT_ENCODING_UNICODE);
  const double em = face->units_per_EM;
  state->tolerance = em / 2000;
  state->metrics.ascent = face->ascender;
  state->metrics.descent = -double(face->descender);
  const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
  state->family = face->family_name ? face->family_name : "";
  auto font = std::unique_ptr<OutlineFont>(new OutlineFont(std::move(state)));
  // The cap height from the OS/2 table where it has one (version 2 on), else measured on 'H'.
  FontMetrics& m = font->state_->metrics;
  if (os2 && os2->version >= 2 && os2->sCapHeight > 0) {
    m.cap_height = os2->sCapHeight;
  } else if (const Bounds h = font->glyph('H').outline.bounds(); !h.empty() && h.max.y > 0) {
    m.cap_height = h.max.y;
  } else {
    m.cap_height = 0.7 * em;
  }
  return font;
}

const FontMetrics& OutlineFont::metrics() const noexcept {
  return state_->metrics;
}
const std::string& OutlineFont::family() const noexcept {
  return state_->family;
}

const Glyph& OutlineFont::glyph(char32_t c) const {
  const std::lock_guard lock(state_->mutex);
  if (auto it = state_->glyphs.find(c); it != state_->glyphs.end()) return it->second;
  FT_Face face = state_->face;
  const FT_UInt index = FT_Get_Char_Index(face, c);  // 0, the .notdef glyph, when missing
  Glyph glyph;
  if (FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0 &&
      face->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
    Flattener flattener;
    flattener.tolerance = state_->tolerance;
    FT_Outline_Funcs funcs{};
    funcs.move_to = move_to;
    funcs.line_to = line_to;
    funcs.conic_to = conic_to;
    funcs.cubic_to = cubic_to;
    FT_Outline_Decompose(&face->glyph->outline, &funcs, &flattener);
    glyph.outline = std::move(flattener.path);
    glyph.advance = double(face->glyph->advance.x);
  }
  return state_->glyphs.emplace(c, std::move(glyph)).first->second;
}

double OutlineFont::kerning(char32_t left, char32_t right) const {
  FT_Face face = state_->face;
  if (!FT_HAS_KERNING(face)) return 0;
  const std::lock_guard lock(state_->mutex);
  FT_Vector v{};
  FT_Get_Kerning(face, FT_Get_Char_Index(face, left), FT_Get_Char_Index(face, right),
                 FT_KERNING_UNSCALED, &v);
  return double(v.x);
}

std::string default_font_path() {
  if (const char* env = std::getenv("FACET_FONT"); env && *env) return env;
  const char* debian = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::error_code ec;
  return std::filesystem::exists(debian, ec) ? debian : "";
}

}  // namespace facet::raster
