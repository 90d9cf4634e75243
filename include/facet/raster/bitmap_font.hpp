// The built-in bitmap font: printable ASCII in a 5×7 matrix on a 6-unit advance, with two rows
// of descender (for g, j, p, q, y and a few marks). One font unit is one font pixel; each glyph
// outline is the union of its lit pixels, so it can be scaled, slanted and rotated like any
// outline and antialiased by the area coverage filler.
#pragma once

#include <array>
#include <cstdint>

#include "facet/raster/font.hpp"

namespace facet::raster {

class BitmapFont final : public Font {
 public:
  static constexpr int kColumns = 5, kRows = 9, kCapRows = 7, kAdvance = 6;

  // The one shared instance.
  static const BitmapFont& builtin();

  const FontMetrics& metrics() const noexcept override { return metrics_; }
  // Code points outside printable ASCII get a hollow box.
  const Glyph& glyph(char32_t c) const override;

  // Row r of a glyph's matrix, top row (height 6) first; bit 4 is the leftmost column.
  static std::array<std::uint8_t, kRows> rows(char32_t c) noexcept;

 private:
  BitmapFont();
  FontMetrics metrics_;
  std::array<Glyph, 96> glyphs_;  // ' ' … '~', then the box
};

}  // namespace facet::raster
