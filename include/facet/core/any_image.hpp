// AnyImage — an 8-bit image whose format is known only at run time (what a file decodes to),
// and ByteImageView, the read-only view of one that the file writers accept.
#pragma once

#include <cstddef>
#include <cstdint>
#include <variant>

#include "facet/core/image.hpp"

namespace facet {

using AnyImage = std::variant<ImageRgba8, ImageRgb8, ImageGray8>;

PixelFormat format_of(const AnyImage& image) noexcept;
int width_of(const AnyImage& image) noexcept;
int height_of(const AnyImage& image) noexcept;

// A read-only view of 8-bit pixels of one of the formats rgba8, rgb8 or gray8, bottom row first.
struct ByteImageView {
  PixelFormat format = PixelFormat::kRgba8;
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t row_bytes = 0;  // distance between row starts

  ByteImageView() = default;
  ByteImageView(ImageView<const Rgba8> v) noexcept;         // NOLINT(google-explicit-constructor)
  ByteImageView(ImageView<const Rgb8> v) noexcept;          // NOLINT(google-explicit-constructor)
  ByteImageView(ImageView<const std::uint8_t> v) noexcept;  // NOLINT(google-explicit-constructor)
  ByteImageView(const ImageRgba8& image) noexcept : ByteImageView(image.view()) {}  // NOLINT
  ByteImageView(const ImageRgb8& image) noexcept : ByteImageView(image.view()) {}   // NOLINT
  ByteImageView(const ImageGray8& image) noexcept : ByteImageView(image.view()) {}  // NOLINT
  ByteImageView(const AnyImage& image) noexcept;  // NOLINT(google-explicit-constructor)

  int channels() const noexcept { return channel_count(format); }
  const std::uint8_t* row(int y) const noexcept { return data + y * row_bytes; }
};

// Format conversions. Gray expands to equal RGB; RGB to gray uses the Rec. 601 luma weights
// (0.299, 0.587, 0.114, the Y of YIQ) on the stored values; dropping alpha discards it.
ImageRgba8 to_rgba8(const ByteImageView& image);
ImageRgb8 to_rgb8(const ByteImageView& image);
ImageGray8 to_gray8(const ByteImageView& image);

// Quantizes float colour to 8 bits: each channel clamped to [0,1], then round(255·v).
ImageRgba8 to_rgba8(ImageView<const glm::vec4> image);

}  // namespace facet
