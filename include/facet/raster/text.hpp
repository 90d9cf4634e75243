// Text layout with the GKS text attributes. A string becomes one path: its glyph outlines
// scaled, spaced, ordered along the text path, aligned, and turned to the up vector.
//
//   height     the capital height, in pixels
//   expansion  width over the font's natural width (1 = as designed)
//   spacing    extra space between character bodies, as a fraction of the height (may be < 0)
//   up         the character up vector; the baseline runs at right angles to it, clockwise
//   path       the direction successive characters go: right, left, up or down
//   alignment  which point of the text extent lands on the origin: horizontally left, centre
//              or right; vertically top, cap line, half line, baseline or bottom. "Normal" picks
//              GKS's default for the path: (left, base) for right, (right, base) for left,
//              (centre, base) for up and (centre, top) for down.
#pragma once

#include <string_view>
#include <vector>

#include "facet/raster/font.hpp"

namespace facet::raster {

enum class TextPath { kRight, kLeft, kUp, kDown };
enum class HorizontalAlign { kNormal, kLeft, kCentre, kRight };
enum class VerticalAlign { kNormal, kTop, kCap, kHalf, kBase, kBottom };

struct TextStyle {
  double height = 12;
  double expansion = 1;
  double spacing = 0;
  glm::dvec2 up{0, 1};
  TextPath path = TextPath::kRight;
  HorizontalAlign horizontal = HorizontalAlign::kNormal;
  VerticalAlign vertical = VerticalAlign::kNormal;
};

// The outline of `utf8` placed at `origin`, to fill with the non-zero rule. Invalid UTF-8
// bytes become U+FFFD. Throws kInvalidArgument for a height or expansion that is not positive
// and finite, a zero or non-finite up vector, or more than 65536 characters.
Path layout_text(const Font& font, std::string_view utf8, glm::dvec2 origin,
                 const TextStyle& style);

// The same, one path per character (empty for blanks), for clipping character by character.
std::vector<Path> layout_text_characters(const Font& font, std::string_view utf8, glm::dvec2 origin,
                                         const TextStyle& style);

// The code points of a UTF-8 string.
std::u32string decode_utf8(std::string_view utf8);

}  // namespace facet::raster
