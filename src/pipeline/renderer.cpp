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

void Renderer::clear(Framebuffer& fb, const ClearValues& values) {
  const PixelRect r = target_rect(fb);
  if (r.empty()) return;
  const auto& m = state_.color_mask;
  const bool all_channels = m[0] && m[1] && m[2] && m[3];
  const FramebufferPlanes& planes = fb.planes();
  const glm::vec4 c = values.color.value_or(glm::vec4(0));
  const Rgba8 c8 = to_rgba8(c);
  const float depth = store_depth(planes.d24, std::clamp(values.depth.value_or(1.0f), 0.0f, 1.0f));
  const std::uint8_t smask = state_.stencil.front.write_mask;
  const auto width = static_cast<std::size_t>(r.x1 - r.x0);
  // Rows in bands on the workers (a whole-frame clear is some megabytes of stores, which one
  // core alone takes milliseconds for); a row is one fill where no channel or bit is masked.
  // Affine, as the tiles are drawn (renderer.hpp): a worker clears about the rows of the tiles
  // it will draw.
  constexpr std::size_t kRowsPerTask = 32;
  const auto y0 = static_cast<std::size_t>(r.y0), y1 = static_cast<std::size_t>(r.y1);
  pool_.parallel_for(
      y0, y1, kRowsPerTask,
      [&](std::size_t lo, std::size_t hi) {
        for (int sample = 0; sample < fb.samples(); ++sample) {
          const auto s = static_cast<std::size_t>(sample);
          for (std::size_t y = lo; y < hi; ++y) {
            const std::size_t first = y * planes.width + static_cast<std::size_t>(r.x0);
            if (values.color) {
              // Every attachment, through the colour mask.
              auto fill_row = [&](auto* row, auto value) {
                if (all_channels) {
                  std::fill_n(row, width, value);
                } else {
                  for (std::size_t x = 0; x < width; ++x) store_masked(m, value, row[x]);
                }
              };
              for (int k = 0; k < planes.attachments; ++k) {
                if (values.attachment >= 0 && k != values.attachment) continue;
                const auto a = static_cast<std::size_t>(k);
                if (planes.formats[a] == ColorFormat::kRgba8)
                  fill_row(static_cast<Rgba8*>(planes.color[a][s]) + first, c8);
                else
                  fill_row(static_cast<glm::vec4*>(planes.color[a][s]) + first, c);
              }
            }
            if (values.depth && state_.depth_write)
              std::fill_n(planes.depth[s] + first, width, depth);
            if (values.stencil) {
              std::uint8_t* row = planes.stencil[s] + first;
              for (std::size_t x = 0; x < width; ++x)
                row[x] =
                    static_cast<std::uint8_t>((*values.stencil & smask) | (row[x] & ~smask & 0xFF));
            }
          }
        }
      },
      Schedule::kAffine);
  // A multisampled framebuffer's images show the clear at once, as a resolve would (the
  // cleared samples all hold sample 0's value).
  if (values.color && fb.samples() > 1) {
    for (int k = 0; k < planes.attachments; ++k) {
      const auto a = static_cast<std::size_t>(k);
      for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
          const std::size_t i =
              static_cast<std::size_t>(y) * planes.width + static_cast<std::size_t>(x);
          if (planes.formats[a] == ColorFormat::kRgba8)
            fb.color(k)(x, y) = static_cast<const Rgba8*>(planes.color[a][0])[i];
          else
            fb.color_f32(k)(x, y) = static_cast<const glm::vec4*>(planes.color[a][0])[i];
        }
      }
    }
  }
}

}  // namespace facet::pipeline
