// Framebuffer allocation and clears.
#include "facet/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace facet::pipeline {

Framebuffer::Framebuffer(int width, int height)
    : color_(width, height, Rgba8{0, 0, 0, 0}),
      depth_(width, height, 1.0f),
      stencil_(width, height, std::uint8_t{0}) {}

void Framebuffer::clear_color(glm::vec4 rgba) {
  fill(color_.view(), to_rgba8(rgba));
}

void Framebuffer::clear_depth(float depth) {
  fill(depth_.view(), std::clamp(depth, 0.0f, 1.0f));
}

}  // namespace facet::pipeline

namespace facet::pipeline {

void Framebuffer::clear_stencil(std::uint8_t value) {
  fill(stencil_.view(), value);
}

}  // namespace facet::pipeline
