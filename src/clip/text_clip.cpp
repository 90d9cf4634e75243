// The three text clipping strategies.
#include "facet/clip/text_clip.hpp"

#include <algorithm>
#include <cmath>

namespace facet::clip {
namespace {

bool box_fits(const CharBox& c, const ClipWindow& w) noexcept {
  return c.x >= w.xmin && c.y >= w.ymin && c.x + c.width <= w.xmax && c.y + c.height <= w.ymax;
}

}  // namespace

bool string_fits(std::span<const CharBox> characters, const ClipWindow& w) noexcept {
  return std::ranges::all_of(characters, [&](const CharBox& c) { return box_fits(c, w); });
}

std::vector<bool> characters_that_fit(std::span<const CharBox> characters,
                                      const ClipWindow& w) noexcept {
  std::vector<bool> fit;
  fit.reserve(characters.size());
  for (const CharBox& c : characters) fit.push_back(box_fits(c, w));
  return fit;
}

std::optional<PixelRect> visible_pixels(int x, int y, int width, int height, const ClipWindow& w) {
  // Pixel i is visible when xmin ≤ x + i + ½ ≤ xmax.
  auto range = [](int origin, int n, double lo, double hi) {
    const double first = std::ceil(lo - origin - 0.5), last = std::floor(hi - origin - 0.5);
    return std::pair<int, int>{static_cast<int>(std::max(0.0, first)),
                               static_cast<int>(std::min(double(n - 1), last))};
  };
  const auto [i0, i1] = range(x, width, w.xmin, w.xmax);
  const auto [j0, j1] = range(y, height, w.ymin, w.ymax);
  if (width <= 0 || height <= 0 || i0 > i1 || j0 > j1) return std::nullopt;
  return PixelRect{i0, j0, i1 - i0 + 1, j1 - j0 + 1};
}

}  // namespace facet::clip
