// Clipping of text as the texts describe it, on laid-out character boxes: all-or-none string
// clipping (draw the string only if all of it fits), all-or-none character clipping (draw each
// character that fits), and per-pixel clipping of a character's bitmap (draw the pixels inside).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "facet/clip/clip_window.hpp"

namespace facet::clip {

// A character cell: its bottom-left corner and size, in the window's coordinates.
struct CharBox {
  double x = 0, y = 0, width = 0, height = 0;
};

bool string_fits(std::span<const CharBox> characters, const ClipWindow& w) noexcept;
std::vector<bool> characters_that_fit(std::span<const CharBox> characters,
                                      const ClipWindow& w) noexcept;

// The pixels of a glyph bitmap (width × height pixels, bottom-left pixel at integer position
// (x, y)) that fall inside the window, as a sub-rectangle of the bitmap in its own pixel
// coordinates; nothing when no pixel centre is inside. Pixel (i, j) has its centre at
// (x + i + ½, y + j + ½).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};
std::optional<PixelRect> visible_pixels(int x, int y, int width, int height, const ClipWindow& w);

}  // namespace facet::clip
