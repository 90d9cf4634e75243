// Outline fonts through FreeType: TrueType, OpenType/CFF and Type 1 glyph outlines, unhinted
// and in font units, with their quadratic and cubic Bézier pieces flattened to within 1/2000 em
// (half a pixel at 1000-pixel text) and filled by Facet's own polygon filler.
#pragma once

#include <memory>
#include <string>

#include "facet/raster/font.hpp"

namespace facet::raster {

class OutlineFont final : public Font {
 public:
  // Throws Error (kIo) naming the file when it cannot be read or is not a font.
  static std::unique_ptr<OutlineFont> load(const std::string& path);
  ~OutlineFont() override;

  const FontMetrics& metrics() const noexcept override;
  const Glyph& glyph(char32_t c) const override;
  double kerning(char32_t left, char32_t right) const override;
  const std::string& family() const noexcept;

 private:
  struct State;
  explicit OutlineFont(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// The font text uses by default: $FACET_FONT if set, else DejaVu Sans from Debian's
// fonts-dejavu-core. Empty when neither exists.
std::string default_font_path();

}  // namespace facet::raster
