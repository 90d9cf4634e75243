// Ordered dithering, error diffusion and halftone patterns.
#include "facet/core/dither.hpp"

#include <algorithm>
#include <cmath>

#include "facet/core/error.hpp"

namespace facet {

std::vector<int> bayer_matrix(int n) {
  if (n != 2 && n != 4 && n != 8 && n != 16)
    throw_invalid_argument("Bayer matrix size", n, "must be 2, 4, 8 or 16");
  std::vector<int> m = {0, 2, 3, 1};
  for (int size = 2; size < n; size *= 2) {
    std::vector<int> next(static_cast<std::size_t>(4 * size * size));
    const int quadrant[4] = {0, 2, 3, 1};  // added to 4·M in each quarter
    for (int q = 0; q < 4; ++q) {
      const int qx = q % 2, qy = q / 2;
      for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
          next[static_cast<std::size_t>((qy * size + y) * 2 * size + qx * size + x)] =
              4 * m[static_cast<std::size_t>(y * size + x)] + quadrant[q];
        }
      }
    }
    m = std::move(next);
  }
  return m;
}

namespace {

void check_levels(int levels) {
  if (levels < 2 || levels > 256) throw_invalid_argument("levels", levels, "must be 2 to 256");
}

// The channel value of level k of L.
std::uint8_t level_value(int k, int levels) {
  return static_cast<std::uint8_t>((k * 255 + (levels - 1) / 2) / (levels - 1));
}

}  // namespace

ImageRgba8 ordered_dither(const ImageRgba8& image, int levels, int matrix_size) {
  check_levels(levels);
  const std::vector<int> m = bayer_matrix(matrix_size);
  const double cells = static_cast<double>(matrix_size * matrix_size);
  ImageRgba8 out = image;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const double threshold =
          (m[static_cast<std::size_t>((y % matrix_size) * matrix_size + x % matrix_size)] + 0.5) /
          cells;
      auto quantize = [&](std::uint8_t v) {
        const double scaled = v / 255.0 * (levels - 1);
        const int base = static_cast<int>(std::floor(scaled));
        const int k = std::min(levels - 1, base + (scaled - base > threshold ? 1 : 0));
        return level_value(k, levels);
      };
      Rgba8& p = out(x, y);
      p = {quantize(p.r), quantize(p.g), quantize(p.b), p.a};
    }
  }
  return out;
}

ImageRgba8 floyd_steinberg(const ImageRgba8& image, int levels, bool serpentine) {
  check_levels(levels);
  const int w = image.width(), h = image.height();
  ImageRgba8 out = image;
  // The running values with the diffused error, three channels per pixel, two rows at a time.
  std::vector<float> row(static_cast<std::size_t>(3 * w)), below(static_cast<std::size_t>(3 * w));
  auto load = [&](std::vector<float>& r, int y) {
    for (int x = 0; x < w; ++x) {
      const Rgba8 p = image(x, y);
      r[static_cast<std::size_t>(3 * x)] = p.r;
      r[static_cast<std::size_t>(3 * x + 1)] = p.g;
      r[static_cast<std::size_t>(3 * x + 2)] = p.b;
    }
  };
  if (h > 0) load(row, 0);
  const float step = 255.0f / static_cast<float>(levels - 1);
  for (int y = 0; y < h; ++y) {
    if (y + 1 < h) load(below, y + 1);
    const bool backwards = serpentine && y % 2 == 1;
    const int dir = backwards ? -1 : 1;
    for (int i = 0; i < w; ++i) {
      const int x = backwards ? w - 1 - i : i;
      std::uint8_t q[3];
      for (int c = 0; c < 3; ++c) {
        const auto at = static_cast<std::size_t>(3 * x + c);
        const float v = std::clamp(row[at], 0.0f, 255.0f);
        const int k = static_cast<int>(std::lround(v / step));
        q[c] = level_value(k, levels);
        const float error = row[at] - static_cast<float>(q[c]);
        auto spread = [&](std::vector<float>& r, int nx, float weight) {
          if (nx >= 0 && nx < w) r[static_cast<std::size_t>(3 * nx + c)] += error * weight;
        };
        spread(row, x + dir, 7.0f / 16);
        if (y + 1 < h) {
          spread(below, x - dir, 3.0f / 16);
          spread(below, x, 5.0f / 16);
          spread(below, x + dir, 1.0f / 16);
        }
      }
      Rgba8& p = out(x, y);
      p = {q[0], q[1], q[2], p.a};
    }
    std::swap(row, below);
  }
  return out;
}

ImageGray8 halftone(const ImageGray8& image, int n) {
  if (n < 2 || n > 4) throw_invalid_argument("halftone cell", n, "must be 2, 3 or 4");
  // The order in which a cell's dots light: Bayer's for 2 and 4; for 3 the texts' pattern,
  // which grows from the centre out.
  const std::vector<int> order =
      n == 3 ? std::vector<int>{6, 8, 4, 1, 0, 3, 5, 2, 7} : bayer_matrix(n);
  ImageGray8 out(image.width() * n, image.height() * n);
  const int dots = n * n;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const int lit = (image(x, y) * dots + 127) / 255;
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const bool on = order[static_cast<std::size_t>(j * n + i)] < lit;
          // Cell row 0 of the pattern is its top row; image rows run bottom-up.
          out(x * n + i, y * n + (n - 1 - j)) = on ? 255 : 0;
        }
      }
    }
  }
  return out;
}

}  // namespace facet
