// Font — what text layout needs from a typeface: glyph outlines and advances in font units
// (y up, the origin on the baseline), and the vertical metrics the GKS alignments refer to.
// Two kinds exist: the built-in bitmap font, whose glyphs are unions of pixel squares, and
// outline fonts read through FreeType.
#pragma once

#include "facet/raster/path.hpp"

namespace facet::raster {

struct FontMetrics {
  double cap_height = 0;  // height of capital letters above the baseline
  double ascent = 0;      // top of the character body above the baseline
  double descent = 0;     // bottom of the character body below the baseline (positive)
};

struct Glyph {
  Path outline;  // filled with the non-zero rule
  double advance = 0;
};

class Font {
 public:
  virtual ~Font() = default;
  virtual const FontMetrics& metrics() const noexcept = 0;
  // The glyph of a Unicode code point; a replacement glyph where the font has none.
  virtual const Glyph& glyph(char32_t c) const = 0;
  // Extra advance between a pair of glyphs (usually negative), in font units.
  virtual double kerning(char32_t, char32_t) const { return 0; }
};

}  // namespace facet::raster
