// The renderer's non-template parts.
#include "facet/pipeline/renderer.hpp"

namespace facet::pipeline {

Renderer::Renderer(int threads) : pool_(threads < 0 ? ThreadPool::hardware_threads() : threads) {}

PixelRect Renderer::target_rect(const Framebuffer& fb) const noexcept {
  PixelRect r{0, 0, fb.width(), fb.height()};
  if (state_.scissor) {
    const ScissorRect& s = *state_.scissor;
    r = r.intersect({s.x, s.y, s.x + s.width, s.y + s.height});
  }
  return r;
}

}  // namespace facet::pipeline
