// Seed fills from an interior point: flood fill (recolour the region of the seed's colour),
// boundary fill (fill up to a boundary colour), 4- or 8-connected, and the span (scan-line)
// seed fill, which fills whole runs and pushes one seed per run above and below.
//
// None of them recurse on the C stack: each keeps an explicit stack, and marks a pixel when it is
// pushed, so no pixel is pushed twice and the stack never exceeds the region's size.
#pragma once

#include <cstdint>
#include <vector>

#include "facet/core/error.hpp"
#include "facet/core/image_view.hpp"

namespace facet::raster {

enum class Connectivity { kFour = 4, kEight = 8 };

namespace detail {

inline void check_seed(int x, int y, int width, int height) {
  if (x < 0 || y < 0 || x >= width || y >= height) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("seed (", x, ", ", y, ") is outside the ", width, "x", height, " canvas"));
  }
}

// Fills every pixel reachable from (x, y) through pixels for which `fillable` holds; returns the
// number filled.
template <typename Pixel, typename Fillable>
std::int64_t fill_region(ImageView<Pixel> image, int x, int y, const Pixel& color,
                         Connectivity connectivity, Fillable fillable) {
  check_seed(x, y, image.width(), image.height());
  if (!fillable(image(x, y))) return 0;
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const int neighbours = static_cast<int>(connectivity);
  std::vector<std::uint32_t> stack;  // packed y·width + x
  const auto w = static_cast<std::uint32_t>(image.width());
  image(x, y) = color;
  stack.push_back(static_cast<std::uint32_t>(y) * w + static_cast<std::uint32_t>(x));
  std::int64_t filled = 1;
  while (!stack.empty()) {
    const std::uint32_t top = stack.back();
    stack.pop_back();
    const int px = static_cast<int>(top % w), py = static_cast<int>(top / w);
    for (int i = 0; i < neighbours; ++i) {
      const int nx = px + kDx[i], ny = py + kDy[i];
      if (!image.contains(nx, ny) || !fillable(image(nx, ny))) continue;
      image(nx, ny) = color;  // mark on push
      ++filled;
      stack.push_back(static_cast<std::uint32_t>(ny) * w + static_cast<std::uint32_t>(nx));
    }
  }
  return filled;
}

}  // namespace detail

// Recolours the connected region of the seed's colour. Filling with the seed's own colour
// changes nothing and returns 0.
template <typename Pixel>
std::int64_t flood_fill(ImageView<Pixel> image, int x, int y, const Pixel& color,
                        Connectivity connectivity = Connectivity::kFour) {
  detail::check_seed(x, y, image.width(), image.height());
  const Pixel old = image(x, y);
  if (old == color) return 0;
  return detail::fill_region(image, x, y, color, connectivity,
                             [&](const Pixel& p) { return p == old; });
}

// Fills outwards from the seed until pixels of the boundary colour (pixels already of the fill
// colour also stop it, as in the texts' algorithm).
template <typename Pixel>
std::int64_t boundary_fill(ImageView<Pixel> image, int x, int y, const Pixel& color,
                           const Pixel& boundary, Connectivity connectivity = Connectivity::kFour) {
  return detail::fill_region(image, x, y, color, connectivity,
                             [&](const Pixel& p) { return !(p == boundary) && !(p == color); });
}

// The 4-connected scan-line seed fill: pop a seed, extend it left and right to the ends of its
// run, fill the run, and push the leftmost pixel of each fillable run in the rows above and
// below that touches it.
template <typename Pixel>
std::int64_t span_flood_fill(ImageView<Pixel> image, int x, int y, const Pixel& color) {
  detail::check_seed(x, y, image.width(), image.height());
  const Pixel old = image(x, y);
  if (old == color) return 0;
  std::vector<std::pair<int, int>> stack{{x, y}};
  std::int64_t filled = 0;
  while (!stack.empty()) {
    auto [sx, sy] = stack.back();
    stack.pop_back();
    if (!(image(sx, sy) == old)) continue;
    int left = sx, right = sx;
    while (left > 0 && image(left - 1, sy) == old) --left;
    while (right + 1 < image.width() && image(right + 1, sy) == old) ++right;
    for (int i = left; i <= right; ++i) image(i, sy) = color;
    filled += right - left + 1;
    for (int ny : {sy - 1, sy + 1}) {
      if (ny < 0 || ny >= image.height()) continue;
      for (int i = left; i <= right; ++i) {
        if (image(i, ny) == old && (i == left || !(image(i - 1, ny) == old)))
          stack.push_back({i, ny});
      }
    }
  }
  return filled;
}

}  // namespace facet::raster
