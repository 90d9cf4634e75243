// Framebuffer — the buffers a renderer draws into, all with row 0 at the bottom (GL window
// coordinates):
//
//   - up to eight colour attachments, each RGBA8 (fixed point, clamped to [0, 1]) or RGBA32F
//     (float, unclamped); a fragment shader writes one colour to all of them or one per
//     attachment (shader.hpp);
//   - depth, D32F (float) or D24 (each depth rounded to the nearest of the 2²⁴ fixed-point
//     values k / (2²⁴ − 1) before the test and the write, so it behaves as a 24-bit buffer);
//   - 8-bit stencil.
//
// A multisampled framebuffer (4 or 8 samples) keeps every buffer per sample; resolve() averages
// the colour samples into each attachment's image. An attachment's image is held by shared
// pointer, so it can be an image the caller owns and reads afterwards, as a texture (render to
// texture: attach_color). A double-buffered framebuffer keeps a front image beside attachment
// 0; swap_buffers() presents what was drawn.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "facet/core/image.hpp"
#include "facet/core/lanes.hpp"

namespace facet::pipeline {

enum class ColorFormat : std::uint8_t { kRgba8, kRgba32F };
enum class DepthFormat : std::uint8_t { kD32F, kD24 };

inline constexpr int kMaxColorAttachments = 8;
inline constexpr int kMaxSamples = 8;

struct FramebufferFormat {
  std::vector<ColorFormat> colors{ColorFormat::kRgba8};  // 0 to kMaxColorAttachments
  DepthFormat depth = DepthFormat::kD32F;
  int samples = 1;  // 1, 4 or 8
  bool double_buffered = false;
};

// Raw addresses of every buffer's samples, for the rasterizers: pixel (x, y) of sample s is
// element y · width + x.
struct FramebufferPlanes {
  int width = 0;
  int samples = 1;
  int attachments = 0;
  bool single_rgba8 = false;  // exactly one colour attachment, RGBA8
  bool d24 = false;
  std::array<ColorFormat, kMaxColorAttachments> formats{};
  std::array<std::array<void*, kMaxSamples>, kMaxColorAttachments> color{};
  std::array<float*, kMaxSamples> depth{};
  std::array<std::uint8_t*, kMaxSamples> stencil{};
};

// D24's rounding of a depth, for a float or for lanes of them (the same operations in each, so
// the scalar and lane rasterizers store the same depths): z clamped to [0, 1] (NaN to 0),
// k = ⌊c · (2²⁴ − 1) + ½⌋, stored as the float nearest k / (2²⁴ − 1). Exactly so in floats
// alone: with A = c · 2²⁴ (exact), n = ⌊A⌋ and f = A − n, c · (2²⁴ − 1) + ½ = n + (f − c + ½),
// so k is n + 1 where f − ½ ≥ c (f − ½ is exact there), n − 1 where f + ½ < c (only for c > ½,
// where f = 0), else n. And k / (2²⁴ − 1) = k · 2⁻²⁴ · (1 + 2⁻²⁴ + 2⁻⁴⁸ + …) lies between half an
// ulp and an ulp above k · 2⁻²⁴ (exact), so the float nearest it is the next one up: the bits
// plus one. (The same values as rounding and dividing in doubles, for every one of the 2³² bit
// patterns, at a fifth of the cost in the lanes: no conversions to doubles, no divisions.)
//
// Eight lanes (AVX code) take a shorter chain to the same k: k = ⌈A − s⌉ with s = ½ below
// c = ½ (where A − ½ is exact and ⌈A − ½⌉ = ⌊A + ½⌋ unless A + ½ is an integer — a tie, which
// c · (2²⁴ − 1) + ½ = A − c + ½ never is), 1 above it (A an integer there, and k = A − 1) and 0
// at it; one rounding instruction, k kept as a float, and its sign bit cleared (⌈−0.5⌉ is −0).
// Also checked for every bit pattern.
template <typename T>
[[gnu::always_inline]] inline T store_depth24(T z) noexcept {
  using namespace simd::detail;
  const T c = simd::clamp01(z);  // NaN to 0
  const T a = c * 16777216.0f;   // 2²⁴
#if FACET_SIMD_X86
  if constexpr (std::is_same_v<T, simd::F8>) {
    const T s = simd::select(c < 0.5f, T{} + 0.5f, simd::select(c > 0.5f, T{} + 1.0f, T{}));
    const auto up = __builtin_ia32_roundps256(reinterpret_cast<__m256>(a - s), 0x0A);  // ⌈·⌉
    const T k = reinterpret_cast<T>(up);
    return from_bits((bits(k * 0x1p-24f) & 0x7FFFFFFF) + one_where(k > 0.0f));
  } else
#endif
  {
    const auto n = truncate(a);
    const T f = a - to_float(n);
    const auto k = n + one_where(f - 0.5f >= c) - one_where(f + 0.5f < c);
    return from_bits(bits(to_float(k) * 0x1p-24f) + one_where(k > 0));
  }
}

// A depth value as the buffer stores it: D24 rounds to 24-bit fixed point (store_depth24).
inline float store_depth(bool d24, float z) noexcept {
  return d24 ? store_depth24(z) : z;
}

class Framebuffer {
 public:
  // Throws kInvalidArgument for sizes outside the image limits, a sample count other than 1, 4
  // or 8, more than eight colour attachments, or double buffering without an RGBA8 attachment 0.
  Framebuffer(int width, int height, int samples = 1);
  Framebuffer(int width, int height, const FramebufferFormat& format);

  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  Framebuffer(Framebuffer&&) noexcept = default;
  Framebuffer& operator=(Framebuffer&&) noexcept = default;

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  int samples() const noexcept { return samples_; }
  int color_attachments() const noexcept { return static_cast<int>(colors_.size()); }
  ColorFormat color_format(int attachment) const;
  DepthFormat depth_format() const noexcept { return depth_format_; }
  bool double_buffered() const noexcept { return front_ != nullptr; }

  // An attachment's image (multisampled: as of the last resolve()). Throws kInvalidArgument
  // for an attachment that does not exist or has the other format.
  ImageRgba8& color(int attachment = 0);
  const ImageRgba8& color(int attachment = 0) const;
  ImageRgbaF32& color_f32(int attachment = 0);
  const ImageRgbaF32& color_f32(int attachment = 0) const;
  // Shares an attachment's image, e.g. to read it as a texture after drawing.
  std::shared_ptr<ImageRgba8> share_color(int attachment = 0);
  std::shared_ptr<ImageRgbaF32> share_color_f32(int attachment = 0);
  // Makes `image` (the framebuffer's size) the attachment's image, so drawing (or, when
  // multisampled, resolving) lands in it; the attachment takes the image's format.
  void attach_color(int attachment, std::shared_ptr<ImageRgba8> image);
  void attach_color(int attachment, std::shared_ptr<ImageRgbaF32> image);

  DepthImage& depth() noexcept { return depth_samples_[0]; }
  const DepthImage& depth() const noexcept { return depth_samples_[0]; }
  StencilImage& stencil() noexcept { return stencil_samples_[0]; }
  const StencilImage& stencil() const noexcept { return stencil_samples_[0]; }
  // Sample s (0 ≤ s < samples()) of an attachment (RGBA8 or RGBA32F), depth and stencil; with
  // one sample, colour sample 0 is color().
  ImageRgba8& color_sample(int s, int attachment = 0);
  ImageRgbaF32& color_sample_f32(int s, int attachment = 0);
  DepthImage& depth_sample(int s) noexcept { return depth_samples_[static_cast<std::size_t>(s)]; }
  StencilImage& stencil_sample(int s) noexcept {
    return stencil_samples_[static_cast<std::size_t>(s)];
  }

  // Every attachment and sample set to one value (the renderer's clear honours masks and the
  // scissor); RGBA8 clamps the colour.
  void clear_color(glm::vec4 rgba);
  void clear_depth(float depth = 1);
  void clear_stencil(std::uint8_t value = 0);
  // Averages each attachment's samples into its image (nothing to do with one sample).
  void resolve();
  // Double buffering: resolves, then exchanges attachment 0's image with the front image.
  // Throws kInvalidArgument for a single-buffered framebuffer.
  void swap_buffers();
  const ImageRgba8& front() const;
  // Exchanges attachment 0's image with the front image without resolving, so that draws
  // reach the front buffer (GL's glDrawBuffer(GL_FRONT)); a second call exchanges them back.
  // Throws kInvalidArgument for a single-buffered or a multisampled framebuffer (whose front
  // image is a resolved picture, without samples to draw into).
  void exchange_front();

  // glReadPixels: the pixels of [x, x + w) × [y, y + h) of an attachment, as 8-bit (float
  // colour clamped and rounded) or float; a multisampled framebuffer gives its samples'
  // average, without needing resolve(). Depth and stencil come from sample 0. Throws
  // kInvalidArgument for a rectangle outside the framebuffer.
  ImageRgba8 read_pixels(int x, int y, int w, int h, int attachment = 0) const;
  ImageRgbaF32 read_pixels_f32(int x, int y, int w, int h, int attachment = 0) const;
  DepthImage read_depth(int x, int y, int w, int h) const;
  StencilImage read_stencil(int x, int y, int w, int h) const;

  const FramebufferPlanes& planes() const noexcept { return planes_; }

 private:
  struct Attachment {
    ColorFormat format = ColorFormat::kRgba8;
    std::shared_ptr<ImageRgba8> rgba8;  // the image of an RGBA8 attachment
    std::shared_ptr<ImageRgbaF32> rgba32f;
    std::vector<ImageRgba8> rgba8_samples;  // multisampled only
    std::vector<ImageRgbaF32> rgba32f_samples;
  };

  const Attachment& attachment(int index) const;
  Attachment& attachment(int index) {
    return const_cast<Attachment&>(std::as_const(*this).attachment(index));
  }
  void allocate_samples(Attachment& a) const;
  void update_planes();
  Rgba8 resolved_rgba8(const Attachment& a, int x, int y) const;
  glm::vec4 resolved_f32(const Attachment& a, int x, int y) const;
  void check_rect(int x, int y, int w, int h) const;

  int width_ = 0, height_ = 0;
  int samples_ = 1;
  DepthFormat depth_format_ = DepthFormat::kD32F;
  std::vector<Attachment> colors_;
  std::vector<DepthImage> depth_samples_;
  std::vector<StencilImage> stencil_samples_;
  std::unique_ptr<ImageRgba8> front_;
  FramebufferPlanes planes_;
};

// Rounds v in [0, 2²³) to the nearest integer, ties to even (IEEE's default rounding, which
// Mesa's conversions to 8 bits use too): adding 2²³ leaves no bits below the units, so the sum
// is rounded there, and subtracting it again is exact. The lanes round the same way
// (lane_raster.hpp), so both paths give the same bytes.
inline float round_to_even(float v) noexcept {
  constexpr float kUnitsOnly = 8388608.0f;  // 2²³
  return (v + kUnitsOnly) - kUnitsOnly;
}

// A colour in [0, 1] as 8-bit RGBA (clamped, rounded to nearest, ties to even), and back.
inline Rgba8 to_rgba8(glm::vec4 c) noexcept {
  auto u8 = [](float v) {
    v = v > 0 ? (v < 1 ? v : 1) : 0;  // NaN → 0
    return static_cast<std::uint8_t>(round_to_even(v * 255.0f));
  };
  return {u8(c.r), u8(c.g), u8(c.b), u8(c.a)};
}
inline glm::vec4 to_vec4(Rgba8 c) noexcept {
  return glm::vec4(c.r, c.g, c.b, c.a) * (1.0f / 255.0f);
}

}  // namespace facet::pipeline
