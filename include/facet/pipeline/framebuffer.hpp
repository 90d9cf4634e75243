// Framebuffer — the colour (RGBA8), depth (32-bit float) and stencil (8-bit) buffers a renderer
// draws into, all with row 0 at the bottom (GL window coordinates). A multisampled framebuffer
// (4 or 8 samples) keeps colour, depth and stencil per sample; resolve() averages the colour
// samples into color().
#pragma once

#include <vector>

#include <glm/vec4.hpp>

#include "facet/core/image.hpp"

namespace facet::pipeline {

class Framebuffer {
 public:
  // Throws kInvalidArgument for sizes outside the image limits or a sample count other than
  // 1, 4 or 8.
  Framebuffer(int width, int height, int samples = 1);

  int width() const noexcept { return color_.width(); }
  int height() const noexcept { return color_.height(); }
  int samples() const noexcept { return samples_; }
  // The colour buffer; when multisampled, as of the last resolve().
  ImageRgba8& color() noexcept { return color_; }
  const ImageRgba8& color() const noexcept { return color_; }
  DepthImage& depth() noexcept { return depth_samples_[0]; }
  const DepthImage& depth() const noexcept { return depth_samples_[0]; }
  StencilImage& stencil() noexcept { return stencil_samples_[0]; }
  const StencilImage& stencil() const noexcept { return stencil_samples_[0]; }
  // Sample s (0 ≤ s < samples()) of each buffer; with one sample, colour sample 0 is color().
  ImageRgba8& color_sample(int s) noexcept {
    return samples_ == 1 ? color_ : color_samples_[static_cast<std::size_t>(s)];
  }
  DepthImage& depth_sample(int s) noexcept { return depth_samples_[static_cast<std::size_t>(s)]; }
  StencilImage& stencil_sample(int s) noexcept {
    return stencil_samples_[static_cast<std::size_t>(s)];
  }

  void clear_color(glm::vec4 rgba);
  void clear_depth(float depth = 1);
  void clear_stencil(std::uint8_t value = 0);
  // Averages the colour samples of each pixel into color() (nothing to do with one sample).
  void resolve();

 private:
  int samples_ = 1;
  ImageRgba8 color_;
  std::vector<ImageRgba8> color_samples_;  // empty with one sample
  std::vector<DepthImage> depth_samples_;
  std::vector<StencilImage> stencil_samples_;
};

// A colour in [0, 1] as 8-bit RGBA (rounded, clamped), and back.
inline Rgba8 to_rgba8(glm::vec4 c) noexcept {
  auto u8 = [](float v) {
    v = v < 0 ? 0 : (v > 1 ? 1 : v);
    return static_cast<std::uint8_t>(v * 255.0f + 0.5f);
  };
  return {u8(c.r), u8(c.g), u8(c.b), u8(c.a)};
}
inline glm::vec4 to_vec4(Rgba8 c) noexcept {
  return glm::vec4(c.r, c.g, c.b, c.a) * (1.0f / 255.0f);
}

}  // namespace facet::pipeline
