// Scan conversion of one set-up triangle inside a rectangle of pixels (a tile, or the whole
// target for the reference path): the edge tests, then the per-fragment operations
// (fragment_operations.hpp).
//
// Edge functions are integers stepped exactly from pixel to pixel, and every interpolated value
// is computed from them at the pixel alone, so a pixel's result does not depend on how the
// triangle was traversed: tiles and the reference rasterizer give identical images.
#pragma once

#include "facet/pipeline/fragment_operations.hpp"
#include "facet/pipeline/sample_pattern.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

// Multisampled: coverage and depth at each sample position, the shader once per pixel at its
// centre (GL without sample shading), colour written to the covered samples that pass.
template <int N, typename FragmentShader, bool kSingle>
void rasterize_triangle_samples(const TriangleSetup<N>& t, const PixelRect& r,
                                const RenderState& state, const FramebufferPlanes& planes,
                                FragmentShader& shader) {
  const std::span<const SampleOffset> pattern = sample_pattern(planes.samples);
  const int count = static_cast<int>(pattern.size());
  const std::int64_t half = kSubpixel / 2;
  Fragment<N> frag;
  frag.front_facing = t.front_facing;
  const StencilFace& face = t.front_facing ? state.stencil.front : state.stencil.back;
  float z[kMaxSamples];
  const auto base = PixelTarget<kSingle>::of(planes);
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      const std::int64_t px = x * kSubpixel + half, py = y * kSubpixel + half;
      std::uint32_t covered = 0;
      for (int i = 0; i < count; ++i) {
        const std::int64_t sx = px + pattern[static_cast<std::size_t>(i)].dx;
        const std::int64_t sy = py + pattern[static_cast<std::size_t>(i)].dy;
        std::int64_t e[3];
        for (int k = 0; k < 3; ++k) e[k] = t.a[k] * sx + t.b[k] * sy + t.c[k];
        if ((e[0] + t.bias[0]) < 0 || (e[1] + t.bias[1]) < 0 || (e[2] + t.bias[2]) < 0) continue;
        covered |= 1u << i;
        z[i] =
            t.z.at(static_cast<float>(e[1]) * t.inv_area, static_cast<float>(e[2]) * t.inv_area) +
            t.depth_offset;
      }
      if (covered == 0) continue;
      // Varyings at the pixel centre, which may lie outside the triangle (no centroid sampling).
      const glm::vec2 l = barycentrics_at(t, x, y);
      process_samples<N>(
          covered, z, state, face, shader, frag,
          [&](Fragment<N>& f) {
            interpolate(t, x, y, l.x, l.y, t.z.at(l.x, l.y) + t.depth_offset, f);
          },
          base.at(static_cast<std::size_t>(y) * planes.width + static_cast<std::size_t>(x)));
    }
  }
}

template <int N, typename FragmentShader>
void rasterize_triangle(const TriangleSetup<N>& t, const PixelRect& rect, const RenderState& state,
                        Framebuffer& fb, FragmentShader& shader) {
  const PixelRect r = t.bounds.intersect(rect);
  if (r.empty()) return;
  const FramebufferPlanes& planes = fb.planes();
  with_targets(planes, [&](auto single) {
    constexpr bool kSingle = decltype(single)::value;
    if (planes.samples > 1)
      return rasterize_triangle_samples<N, FragmentShader, kSingle>(t, r, state, planes, shader);
    const std::int64_t half = kSubpixel / 2;
    const std::int64_t px0 = r.x0 * kSubpixel + half;
    Fragment<N> frag;
    frag.front_facing = t.front_facing;
    const StencilFace& face = t.front_facing ? state.stencil.front : state.stencil.back;
    const auto base = PixelTarget<kSingle>::of(planes);
    for (int y = r.y0; y < r.y1; ++y) {
      const std::int64_t py = y * kSubpixel + half;
      std::int64_t e[3];
      for (int k = 0; k < 3; ++k) e[k] = t.a[k] * px0 + t.b[k] * py + t.c[k];
      const std::size_t row = static_cast<std::size_t>(y) * planes.width;
      for (int x = r.x0; x < r.x1; ++x) {
        const bool inside =
            (e[0] + t.bias[0]) >= 0 && (e[1] + t.bias[1]) >= 0 && (e[2] + t.bias[2]) >= 0;
        if (inside) {
          const float l1 = static_cast<float>(e[1]) * t.inv_area;
          const float l2 = static_cast<float>(e[2]) * t.inv_area;
          const float z = t.z.at(l1, l2) + t.depth_offset;
          process_fragment<N>(
              z, state, face, shader, frag,
              [&](Fragment<N>& f) { interpolate(t, x, y, l1, l2, z, f); },
              base.at(row + static_cast<std::size_t>(x)));
        }
        for (int k = 0; k < 3; ++k) e[k] += t.a[k] * kSubpixel;
      }
    }
  });
}

}  // namespace facet::pipeline
