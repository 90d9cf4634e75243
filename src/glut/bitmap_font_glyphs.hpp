// The bitmap fonts' glyphs for Facet's own drawing (the pop-up menus), beside GLUT's API to them
// (bitmap_fonts.cpp).
#pragma once

#include <cstdint>

namespace facet::glut {

// The index in kBitmapFontMetrics of the font GLUT's name `id` is (GLUT_BITMAP_8_BY_13 ...),
// or −1.
int bitmap_font_index(const void* id) noexcept;
// Character c's rows in font `index`: bottom to top, (width + 7)/8 bytes each, the leftmost
// pixel the high bit.
const std::uint8_t* bitmap_glyph_rows(int index, unsigned char c) noexcept;

}  // namespace facet::glut
