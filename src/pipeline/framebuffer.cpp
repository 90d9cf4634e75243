// Framebuffer allocation and clears.
#include "facet/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace facet::pipeline {

Framebuffer::Framebuffer(int width, int height)
    : color_(width, height, Rgba8{0, 0, 0, 0}), depth_(width, height, 1.0f) {}

Rgba8 to_rgba8(glm::vec4 c) noexcept {
  auto u8 = [](float v) {
    return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
  };
  return {u8(c.r), u8(c.g), u8(c.b), u8(c.a)};
}

glm::vec4 to_vec4(Rgba8 c) noexcept {
  return glm::vec4(c.r, c.g, c.b, c.a) * (1.0f / 255.0f);
}

void Framebuffer::clear_color(glm::vec4 rgba) { fill(color_.view(), to_rgba8(rgba)); }

void Framebuffer::clear_depth(float depth) { fill(depth_.view(), std::clamp(depth, 0.0f, 1.0f)); }

}  // namespace facet::pipeline
