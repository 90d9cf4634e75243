// Framebuffer — the colour (RGBA8), depth (32-bit float) and stencil (8-bit) buffers a renderer
// draws into, all with row 0 at the bottom (GL window coordinates).
#pragma once

#include <glm/vec4.hpp>

#include "facet/core/image.hpp"

namespace facet::pipeline {

class Framebuffer {
 public:
  // Throws kInvalidArgument for sizes outside the image limits.
  Framebuffer(int width, int height);

  int width() const noexcept { return color_.width(); }
  int height() const noexcept { return color_.height(); }
  ImageRgba8& color() noexcept { return color_; }
  const ImageRgba8& color() const noexcept { return color_; }
  DepthImage& depth() noexcept { return depth_; }
  const DepthImage& depth() const noexcept { return depth_; }
  StencilImage& stencil() noexcept { return stencil_; }
  const StencilImage& stencil() const noexcept { return stencil_; }

  void clear_color(glm::vec4 rgba);
  void clear_depth(float depth = 1);
  void clear_stencil(std::uint8_t value = 0);

 private:
  ImageRgba8 color_;
  DepthImage depth_;
  StencilImage stencil_;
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
