// Colour look-up tables and conversions between indexed and direct colour.
#include "facet/core/palette.hpp"

#include <algorithm>
#include <cmath>

#include "facet/core/error.hpp"

namespace facet {

Palette::Palette(int size) {
  if (size < 1 || size > kMaxSize) {
    throw_invalid_argument("palette size", size, str_cat("must be in [1, ", kMaxSize, "]"));
  }
  entries_.assign(static_cast<std::size_t>(size), Rgba8{0, 0, 0, 255});
}

Palette Palette::grayscale(int n) {
  Palette p(n);
  for (int i = 0; i < n; ++i) {
    const auto g = static_cast<std::uint8_t>(n == 1 ? 0 : std::lround(255.0 * i / (n - 1)));
    p.entries_[i] = {g, g, g, 255};
  }
  return p;
}

Palette Palette::color_cube(int r_levels, int g_levels, int b_levels) {
  for (int levels : {r_levels, g_levels, b_levels}) {
    if (levels < 2) throw_invalid_argument("colour cube levels", levels, "must be at least 2");
  }
  Palette p(r_levels * g_levels * b_levels);
  auto level = [](int i, int n) {
    return static_cast<std::uint8_t>(std::lround(255.0 * i / (n - 1)));
  };
  int index = 0;
  for (int r = 0; r < r_levels; ++r) {
    for (int g = 0; g < g_levels; ++g) {
      for (int b = 0; b < b_levels; ++b) {
        p.entries_[index++] = {level(r, r_levels), level(g, g_levels), level(b, b_levels), 255};
      }
    }
  }
  return p;
}

void Palette::check_index(const char* what, int index) const {
  if (index < 0 || index >= size()) {
    throw_invalid_argument(what, index, str_cat("outside the palette of ", size(), " entries"));
  }
}

const Rgba8& Palette::at(int index) const {
  check_index("palette index", index);
  return entries_[index];
}

void Palette::set(int index, const Rgba8& color) {
  check_index("palette index", index);
  entries_[index] = color;
}

void Palette::rotate(int first, int last, int shift) {
  check_index("first", first);
  check_index("last", last);
  if (last < first) throw_invalid_argument("last", last, str_cat("is before first = ", first));
  const int n = last - first + 1;
  const int k = ((shift % n) + n) % n;
  // Moving entry i to i + k is a right rotation by k.
  std::ranges::rotate(entries_.begin() + first, entries_.begin() + first + (n - k) % n,
                      entries_.begin() + last + 1);
}

int Palette::nearest(const Rgba8& color) const noexcept {
  int best = 0;
  int best_distance = 1 << 30;
  for (int i = 0; i < size(); ++i) {
    const int dr = entries_[i].r - color.r, dg = entries_[i].g - color.g,
              db = entries_[i].b - color.b;
    const int d = dr * dr + dg * dg + db * db;
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

namespace {

template <typename Index>
ImageRgba8 apply(ImageView<const Index> indices, const Palette& palette) {
  ImageRgba8 out(indices.width(), indices.height());
  for (int y = 0; y < indices.height(); ++y) {
    for (int x = 0; x < indices.width(); ++x) {
      const int i = indices(x, y);
      if (i >= palette.size()) {
        throw Error(ErrorKind::kInvalidArgument,
                    str_cat("pixel (", x, ", ", y, ") has index ", i, ", outside the palette of ",
                            palette.size(), " entries"));
      }
      out(x, y) = palette[i];
    }
  }
  return out;
}

}  // namespace

ImageRgba8 apply_palette(ImageView<const std::uint16_t> indices, const Palette& palette) {
  return apply(indices, palette);
}

ImageRgba8 apply_palette(ImageView<const std::uint8_t> indices, const Palette& palette) {
  return apply(indices, palette);
}

IndexImage quantize(const ByteImageView& image, const Palette& palette) {
  const ImageRgba8 rgba = to_rgba8(image);
  IndexImage out(rgba.width(), rgba.height());
  for (int y = 0; y < rgba.height(); ++y) {
    for (int x = 0; x < rgba.width(); ++x) {
      out(x, y) = static_cast<std::uint16_t>(palette.nearest(rgba(x, y)));
    }
  }
  return out;
}

}  // namespace facet
