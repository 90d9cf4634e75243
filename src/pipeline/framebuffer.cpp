// Framebuffer allocation and clears.
#include "facet/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "facet/core/error.hpp"

namespace facet::pipeline {

Framebuffer::Framebuffer(int width, int height, int samples)
    : samples_(samples), color_(width, height, Rgba8{0, 0, 0, 0}) {
  if (samples != 1 && samples != 4 && samples != 8)
    throw_invalid_argument("samples", samples, "must be 1, 4 or 8");
  for (int s = 0; s < samples; ++s) {
    if (samples > 1) color_samples_.emplace_back(width, height, Rgba8{0, 0, 0, 0});
    depth_samples_.emplace_back(width, height, 1.0f);
    stencil_samples_.emplace_back(width, height, std::uint8_t{0});
  }
}

void Framebuffer::clear_color(glm::vec4 rgba) {
  const Rgba8 c = to_rgba8(rgba);
  fill(color_.view(), c);
  for (ImageRgba8& image : color_samples_) fill(image.view(), c);
}

void Framebuffer::clear_depth(float depth) {
  for (DepthImage& image : depth_samples_) fill(image.view(), std::clamp(depth, 0.0f, 1.0f));
}

void Framebuffer::clear_stencil(std::uint8_t value) {
  for (StencilImage& image : stencil_samples_) fill(image.view(), value);
}

void Framebuffer::resolve() {
  if (samples_ == 1) return;
  const auto n = static_cast<unsigned>(samples_);
  for (int y = 0; y < height(); ++y) {
    for (int x = 0; x < width(); ++x) {
      unsigned r = 0, g = 0, b = 0, a = 0;
      for (const ImageRgba8& image : color_samples_) {
        const Rgba8 p = image(x, y);
        r += p.r;
        g += p.g;
        b += p.b;
        a += p.a;
      }
      auto avg = [n](unsigned v) { return static_cast<std::uint8_t>((v + n / 2) / n); };
      color_(x, y) = {avg(r), avg(g), avg(b), avg(a)};
    }
  }
}

}  // namespace facet::pipeline
