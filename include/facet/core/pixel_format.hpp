// Pixel formats and the pixel types that store them.
//
// Each PixelFormat names one in-memory pixel type (PixelTraits<F>::Pixel). Colour formats hold
// sRGB-encoded values, as a frame buffer does; RgbaF32 holds whatever the producer puts in it
// (the pipeline uses it for linear colour). Depth is a float in [0,1], smaller = nearer.
#pragma once

#include <cstdint>
#include <string_view>

#include <glm/vec4.hpp>

namespace facet {

enum class PixelFormat : std::uint8_t {
  kRgba8,     // 8-bit red, green, blue, alpha (straight, not premultiplied)
  kRgb8,      // 8-bit red, green, blue
  kGray8,     // 8-bit luminance
  kRgbaF32,   // 32-bit float red, green, blue, alpha
  kDepthF32,  // 32-bit float depth
  kStencil8,  // 8-bit stencil
  kIndex16,   // 16-bit index into a Palette (indexed colour with up to 65536 entries)
};

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend constexpr bool operator==(const Rgba8&, const Rgba8&) = default;
};

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend constexpr bool operator==(const Rgb8&, const Rgb8&) = default;
};

template <PixelFormat F>
struct PixelTraits;

template <>
struct PixelTraits<PixelFormat::kRgba8> {
  using Pixel = Rgba8;
  static constexpr int kChannels = 4;
  static constexpr double kPeak = 255.0;
  static constexpr double channel(const Pixel& p, int c) noexcept {
    return c == 0 ? p.r : c == 1 ? p.g : c == 2 ? p.b : p.a;
  }
};

template <>
struct PixelTraits<PixelFormat::kRgb8> {
  using Pixel = Rgb8;
  static constexpr int kChannels = 3;
  static constexpr double kPeak = 255.0;
  static constexpr double channel(const Pixel& p, int c) noexcept {
    return c == 0 ? p.r : c == 1 ? p.g : p.b;
  }
};

template <>
struct PixelTraits<PixelFormat::kGray8> {
  using Pixel = std::uint8_t;
  static constexpr int kChannels = 1;
  static constexpr double kPeak = 255.0;
  static constexpr double channel(const Pixel& p, int) noexcept { return p; }
};

template <>
struct PixelTraits<PixelFormat::kRgbaF32> {
  using Pixel = glm::vec4;
  static constexpr int kChannels = 4;
  static constexpr double kPeak = 1.0;
  static constexpr double channel(const Pixel& p, int c) noexcept { return p[c]; }
};

template <>
struct PixelTraits<PixelFormat::kDepthF32> {
  using Pixel = float;
  static constexpr int kChannels = 1;
  static constexpr double kPeak = 1.0;
  static constexpr double channel(const Pixel& p, int) noexcept { return p; }
};

template <>
struct PixelTraits<PixelFormat::kStencil8> {
  using Pixel = std::uint8_t;
  static constexpr int kChannels = 1;
  static constexpr double kPeak = 255.0;
  static constexpr double channel(const Pixel& p, int) noexcept { return p; }
};

template <>
struct PixelTraits<PixelFormat::kIndex16> {
  using Pixel = std::uint16_t;
  static constexpr int kChannels = 1;
  static constexpr double kPeak = 65535.0;
  static constexpr double channel(const Pixel& p, int) noexcept { return p; }
};

// "rgba8", "rgb8", "gray8", "rgba-f32", "depth-f32", "stencil8", "index16".
std::string_view to_string(PixelFormat format) noexcept;
int channel_count(PixelFormat format) noexcept;

}  // namespace facet
