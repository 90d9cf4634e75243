// Placing glyphs: text extent, alignment and orientation.
#include "facet/raster/text.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::raster {

std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int extra = b < 0x80           ? 0
                      : (b >> 5) == 0x6  ? 1
                      : (b >> 4) == 0xE  ? 2
                      : (b >> 3) == 0x1E ? 3
                                         : -1;
    char32_t c = extra == 0 ? b : extra == 1 ? (b & 0x1F) : extra == 2 ? (b & 0x0F) : (b & 0x07);
    bool valid = extra >= 0 && i + static_cast<std::size_t>(extra) < s.size();
    for (int k = 1; valid && k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      valid = (next & 0xC0) == 0x80;
      c = (c << 6) | (next & 0x3F);
    }
    // Overlong forms, surrogates and values past U+10FFFF are invalid too.
    constexpr char32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
    if (valid && (c < kMin[extra] || (c >= 0xD800 && c < 0xE000) || c > 0x10FFFF)) valid = false;
    if (valid) {
      out.push_back(c);
      i += static_cast<std::size_t>(extra) + 1;
    } else {
      out.push_back(0xFFFD);
      ++i;
    }
  }
  return out;
}

std::vector<Path> layout_text_characters(const Font& font, std::string_view utf8, glm::dvec2 origin,
                                         const TextStyle& style) {
  if (!std::isfinite(style.height) || style.height <= 0 || style.height > 1e6)
    throw_invalid_argument("text height", style.height, "must be in (0, 1e6]");
  if (!std::isfinite(style.expansion) || style.expansion <= 0 || style.expansion > 1e3)
    throw_invalid_argument("text expansion", style.expansion, "must be in (0, 1000]");
  if (!std::isfinite(style.spacing) || std::abs(style.spacing) > 1e3)
    throw_invalid_argument("text spacing", style.spacing, "must be finite and within ±1000");
  const double up_length = glm::length(style.up);
  if (!std::isfinite(up_length) || up_length == 0)
    throw Error(ErrorKind::kInvalidArgument, "text up vector: must be finite and non-zero");
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y))
    throw Error(ErrorKind::kInvalidArgument, "text position: must be finite");
  const std::u32string text = decode_utf8(utf8);
  if (text.size() > 65536)
    throw_invalid_argument("text length", text.size(), "must be at most 65536 characters");

  const FontMetrics& m = font.metrics();
  const double scale = style.height / m.cap_height, sx = scale * style.expansion;
  const double gap = style.spacing * style.height;
  const double ascent = m.ascent * scale, descent = m.descent * scale;
  const double body = ascent + descent;
  const bool horizontal = style.path == TextPath::kRight || style.path == TextPath::kLeft;

  // Each character's origin in the text's own frame (x along the baseline, y up).
  const std::size_t n = text.size();
  std::vector<glm::dvec2> at(n);
  std::vector<double> width(n);
  for (std::size_t i = 0; i < n; ++i) width[i] = font.glyph(text[i]).advance * sx;
  double xmin = 0, xmax = 0, top = ascent, cap = style.height, base = 0, bottom = -descent;
  if (horizontal) {
    double x = 0;
    std::vector<double> start(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) x += gap + font.kerning(text[i - 1], text[i]) * sx;
      start[i] = x;
      x += width[i];
    }
    xmax = x;
    for (std::size_t i = 0; i < n; ++i) {
      // Right to left: the first character ends at the right of the extent.
      at[i] = {style.path == TextPath::kRight ? start[i] : xmax - start[i] - width[i], 0};
    }
  } else {
    const double widest = n ? *std::ranges::max_element(width) : 0;
    xmin = -widest / 2;
    xmax = widest / 2;
    const double step = body + gap;
    for (std::size_t i = 0; i < n; ++i) {
      const double k = style.path == TextPath::kUp ? double(i) : -double(i);
      at[i] = {-width[i] / 2, k * step};
    }
    const double highest = n ? (style.path == TextPath::kUp ? double(n - 1) * step : 0) : 0;
    const double lowest = n ? (style.path == TextPath::kUp ? 0 : -double(n - 1) * step) : 0;
    top = highest + ascent;
    cap = highest + style.height;
    base = lowest;
    bottom = lowest - descent;
  }

  HorizontalAlign h = style.horizontal;
  VerticalAlign v = style.vertical;
  if (h == HorizontalAlign::kNormal) {
    h = style.path == TextPath::kRight  ? HorizontalAlign::kLeft
        : style.path == TextPath::kLeft ? HorizontalAlign::kRight
                                        : HorizontalAlign::kCentre;
  }
  if (v == VerticalAlign::kNormal) {
    v = style.path == TextPath::kDown ? VerticalAlign::kTop : VerticalAlign::kBase;
  }
  const double ax = h == HorizontalAlign::kLeft    ? xmin
                    : h == HorizontalAlign::kRight ? xmax
                                                   : 0.5 * (xmin + xmax);
  const double ay = v == VerticalAlign::kTop    ? top
                    : v == VerticalAlign::kCap  ? cap
                    : v == VerticalAlign::kHalf ? 0.5 * (cap + base)
                    : v == VerticalAlign::kBase ? base
                                                : bottom;

  // From the text frame to the canvas: y along the up vector, x at right angles clockwise.
  const glm::dvec2 up = style.up / up_length, right{up.y, -up.x};
  std::vector<Path> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 o = at[i] - glm::dvec2(ax, ay);
    for (const Contour& c : font.glyph(text[i]).outline.contours()) {
      Contour placed;
      placed.reserve(c.size());
      for (glm::dvec2 g : c) {
        const glm::dvec2 local = o + glm::dvec2(g.x * sx, g.y * scale);
        placed.push_back(origin + local.x * right + local.y * up);
      }
      out[i].add(placed);
    }
  }
  return out;
}

Path layout_text(const Font& font, std::string_view utf8, glm::dvec2 origin,
                 const TextStyle& style) {
  Path all;
  for (const Path& p : layout_text_characters(font, utf8, origin, style)) all.append(p);
  return all;
}

}  // namespace facet::raster
