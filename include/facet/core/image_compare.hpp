// Image comparison, for tests and for `facet` itself: per-channel maximum difference, how many
// pixels differ beyond a tolerance, PSNR, and a diff image that shows where.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "facet/core/image.hpp"

namespace facet {

struct ImageDiff {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::array<double, 4> max_channel_diff{};  // largest |a − b| per channel, in stored units
  double max_diff = 0;                       // the largest of those
  std::int64_t differing_pixels = 0;         // pixels with some channel differing by > tolerance
  double differing_fraction = 0;             // differing_pixels / (width · height)
  double psnr = std::numeric_limits<double>::infinity();  // dB over all channels; ∞ if equal

  bool identical() const noexcept { return max_diff == 0; }
};

// Compares two views of the same size (throws kInvalidArgument otherwise). `tolerance` is in
// stored units (0–255 for 8-bit formats); a pixel differs when any channel exceeds it. PSNR uses
// the format's peak value (255, or 1 for float formats).
// `channel(pixel, c)` reads channel c of a pixel as a double.
template <typename Pixel, typename Channel>
ImageDiff compare_views(ImageView<const Pixel> a, ImageView<const Pixel> b, double tolerance,
                        double peak, int channels, Channel channel) {
  if (a.width() != b.width() || a.height() != b.height()) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("compare: images differ in size, ", a.width(), "x", a.height(), " vs ",
                        b.width(), "x", b.height()));
  }
  ImageDiff diff;
  diff.width = a.width();
  diff.height = a.height();
  diff.channels = channels;
  double squared_error = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      bool differs = false;
      for (int c = 0; c < channels; ++c) {
        const double d = std::abs(channel(a(x, y), c) - channel(b(x, y), c));
        diff.max_channel_diff[c] = std::max(diff.max_channel_diff[c], d);
        squared_error += d * d;
        differs = differs || d > tolerance;
      }
      diff.differing_pixels += differs;
    }
  }
  diff.max_diff = *std::ranges::max_element(diff.max_channel_diff);
  const double n = double(a.width()) * a.height();
  diff.differing_fraction = n > 0 ? double(diff.differing_pixels) / n : 0;
  const double mse = n > 0 ? squared_error / (n * channels) : 0;
  if (mse > 0) diff.psnr = 10.0 * std::log10(peak * peak / mse);
  return diff;
}

template <PixelFormat F>
ImageDiff compare(const Image<F>& a, const Image<F>& b, double tolerance = 0) {
  using Traits = PixelTraits<F>;
  return compare_views<typename Traits::Pixel>(a.view(), b.view(), tolerance, Traits::kPeak,
                                               Traits::kChannels, Traits::channel);
}

// A picture of the differences: matching pixels as a dim grey copy of `expected`, differing
// pixels in red, brighter the larger the difference (at least half intensity, so one-step
// differences stay visible).
template <PixelFormat F>
ImageRgba8 diff_image(const Image<F>& expected, const Image<F>& actual, double tolerance = 0) {
  using Traits = PixelTraits<F>;
  (void)compare(expected, actual, tolerance);  // validates the sizes
  ImageRgba8 out(expected.width(), expected.height());
  for (int y = 0; y < expected.height(); ++y) {
    for (int x = 0; x < expected.width(); ++x) {
      double d = 0, level = 0;
      for (int c = 0; c < Traits::kChannels; ++c) {
        const double e = Traits::channel(expected(x, y), c);
        d = std::max(d, std::abs(e - Traits::channel(actual(x, y), c)));
        level += e / Traits::kPeak / Traits::kChannels;
      }
      if (d > tolerance) {
        const double t = std::min(1.0, d / Traits::kPeak);
        out(x, y) = {static_cast<std::uint8_t>(128 + std::lround(127 * t)), 0, 0, 255};
      } else {
        const auto g = static_cast<std::uint8_t>(std::lround(64 * std::clamp(level, 0.0, 1.0)));
        out(x, y) = {g, g, g, 255};
      }
    }
  }
  return out;
}

}  // namespace facet
