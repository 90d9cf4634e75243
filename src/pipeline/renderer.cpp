// The renderer's non-template parts.
#include "facet/pipeline/renderer.hpp"

#include <algorithm>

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

void Renderer::clear(Framebuffer& fb, const ClearValues& values) const {
  const PixelRect r = target_rect(fb);
  if (r.empty()) return;
  const auto& m = state_.color_mask;
  const Rgba8 c = values.color ? to_rgba8(*values.color) : Rgba8{};
  const std::uint8_t smask = state_.stencil.front.write_mask;
  for (int sample = 0; sample < fb.samples(); ++sample) {
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        if (values.color) {
          Rgba8& p = fb.color_sample(sample)(x, y);
          if (m[0]) p.r = c.r;
          if (m[1]) p.g = c.g;
          if (m[2]) p.b = c.b;
          if (m[3]) p.a = c.a;
          if (sample == 0 && fb.samples() > 1) fb.color()(x, y) = p;
        }
        if (values.depth && state_.depth_write)
          fb.depth_sample(sample)(x, y) = std::clamp(*values.depth, 0.0f, 1.0f);
        if (values.stencil) {
          std::uint8_t& st = fb.stencil_sample(sample)(x, y);
          st = static_cast<std::uint8_t>((*values.stencil & smask) | (st & ~smask & 0xFF));
        }
      }
    }
  }
}

}  // namespace facet::pipeline
