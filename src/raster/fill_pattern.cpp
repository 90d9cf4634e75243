// Building fill-pattern tiles from masks and from names.
#include "facet/raster/fill_pattern.hpp"

#include <cctype>
#include <string>
#include <vector>

#include "facet/core/error.hpp"

namespace facet::raster {

FillPattern::FillPattern(ImageRgba8 tile, PatternAnchor anchor)
    : tile_(std::move(tile)), anchor_(anchor) {
  if (tile_.width() <= 0 || tile_.height() <= 0)
    throw Error(ErrorKind::kInvalidArgument, "fill pattern: the tile is empty");
}

FillPattern FillPattern::from_mask(std::string_view text, Rgba8 fg, Rgba8 bg,
                                   PatternAnchor anchor) {
  std::vector<std::string> rows(1);
  for (char c : text) {
    if (c == '/' || std::isspace(static_cast<unsigned char>(c))) {
      if (!rows.back().empty()) rows.emplace_back();
    } else if (c == '0' || c == '1') {
      rows.back() += c;
    } else {
      throw_invalid_argument("pattern mask", std::string(text), "may hold only 0, 1 and '/'");
    }
  }
  if (rows.back().empty()) rows.pop_back();
  if (rows.empty()) throw_invalid_argument("pattern mask", std::string(text), "is empty");
  const std::size_t width = rows.front().size();
  if (width > 256 || rows.size() > 256)
    throw_invalid_argument("pattern mask", std::string(text), "is larger than 256×256");
  for (const std::string& r : rows) {
    if (r.size() != width)
      throw_invalid_argument("pattern mask", std::string(text), "rows differ in length");
  }
  const int w = static_cast<int>(width), h = static_cast<int>(rows.size());
  ImageRgba8 tile(w, h);
  for (int y = 0; y < h; ++y) {
    // The mask's first row is the tile's top row (row 0 is the bottom).
    const std::string& r = rows[static_cast<std::size_t>(h - 1 - y)];
    for (int x = 0; x < w; ++x) tile(x, y) = r[static_cast<std::size_t>(x)] == '1' ? fg : bg;
  }
  return FillPattern(std::move(tile), anchor);
}

FillPattern FillPattern::named(std::string_view name, int size, Rgba8 fg, Rgba8 bg,
                               PatternAnchor anchor) {
  if (size < 2 || size > 256) throw_invalid_argument("pattern size", size, "must be in [2, 256]");
  const int s = size;
  ImageRgba8 tile(s, s, bg);
  auto set = [&](int x, int y) { tile(x, y) = fg; };
  const int half = s / 2;
  for (int y = 0; y < s; ++y) {
    for (int x = 0; x < s; ++x) {
      if (name == "checker") {
        if ((x < half) != (y < half)) set(x, y);
      } else if (name == "hatch") {
        if (x == y) set(x, y);
      } else if (name == "crosshatch") {
        if (x == y || x == s - 1 - y) set(x, y);
      } else if (name == "horizontal") {
        if (y == 0) set(x, y);
      } else if (name == "vertical") {
        if (x == 0) set(x, y);
      } else if (name == "dots") {
        const int dx = x - half, dy = y - half, r = std::max(1, s / 4);
        if (dx * dx + dy * dy <= r * r) set(x, y);
      } else {
        throw_invalid_argument("pattern name", std::string(name),
                               "must be checker, hatch, crosshatch, horizontal, vertical or dots");
      }
    }
  }
  return FillPattern(std::move(tile), anchor);
}

}  // namespace facet::raster
