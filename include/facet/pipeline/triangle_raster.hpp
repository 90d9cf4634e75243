// Scan conversion of one set-up triangle inside a rectangle of pixels (a tile, or the whole
// target for the reference path): the edge tests, then the per-fragment operations
// (fragment_operations.hpp).
//
// Edge functions are integers stepped exactly from pixel to pixel, and every interpolated value
// is computed from them at the pixel alone, so a pixel's result does not depend on how the
// triangle was traversed: tiles and the reference rasterizer give identical images.
#pragma once

#include <algorithm>

#include "facet/pipeline/fragment_operations.hpp"
#include "facet/pipeline/lane_raster.hpp"
#include "facet/pipeline/sample_pattern.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

// The pixels of one row inside all three edges, [x0, x1) within the rectangle's columns: each
// edge function is linear along the row, E(x) = E(r.x0) + (x − r.x0)·A with A = a·kSubpixel,
// so the covered pixels (E + bias ≥ 0 for all three) are found by exact integer division, with
// no test per pixel. `e` holds the edge functions at the row's first pixel centre.
struct RowSpan {
  int x0 = 0, x1 = 0;
};

template <int N>
RowSpan inside_span(const TriangleSetup<N>& t, const PixelRect& r, const std::int64_t e[3]) {
  std::int64_t lo = 0, hi = r.x1 - r.x0;  // offsets from r.x0
  for (int k = 0; k < 3; ++k) {
    const std::int64_t e0 = e[k] + t.bias[k], step = t.a[k] * kSubpixel;
    if (step > 0) {
      if (e0 < 0) lo = std::max(lo, (-e0 + step - 1) / step);  // the first i with e0 + i·step ≥ 0
    } else if (step < 0) {
      if (e0 < 0) return {};
      hi = std::min(hi, e0 / -step + 1);  // past the last i with e0 + i·step ≥ 0
    } else if (e0 < 0) {
      return {};
    }
  }
  if (lo >= hi) return {};
  return {r.x0 + static_cast<int>(lo), r.x0 + static_cast<int>(hi)};
}

// Multisampled: coverage and depth at each sample position, the shader once per pixel at its
// centre (GL without sample shading), colour written to the covered samples that pass.
template <int N, typename FragmentShader, bool kSingle>
void rasterize_triangle_samples(const TriangleSetup<N>& t, const PixelRect& r,
                                const RenderState& state, const FramebufferPlanes& planes,
                                FragmentShader& shader) {
  const std::span<const SampleOffset> pattern = sample_positions(planes.samples, state.multisample);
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

// Fragment by fragment over each row's covered span: the reference rasterizer, and the path for
// the stencil test.
template <int N, typename FragmentShader, bool kSingle>
void rasterize_triangle_scalar(const TriangleSetup<N>& t, const PixelRect& r,
                               const RenderState& state, const FramebufferPlanes& planes,
                               FragmentShader& shader) {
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
    const RowSpan span = inside_span(t, r, e);
    for (int k = 1; k < 3; ++k) e[k] += t.a[k] * kSubpixel * (span.x0 - r.x0);
    const std::size_t row = static_cast<std::size_t>(y) * planes.width;
    for (int x = span.x0; x < span.x1; ++x) {
      const float l1 = static_cast<float>(e[1]) * t.inv_area;
      const float l2 = static_cast<float>(e[2]) * t.inv_area;
      const float z = t.z.at(l1, l2) + t.depth_offset;
      process_fragment<N>(
          z, state, face, shader, frag, [&](Fragment<N>& f) { interpolate(t, x, y, l1, l2, z, f); },
          base.at(row + static_cast<std::size_t>(x)));
      for (int k = 1; k < 3; ++k) e[k] += t.a[k] * kSubpixel;
    }
  }
}

// Draws the triangle's pixels inside `rect`: multisampled, in SIMD lanes (lane_raster.hpp), or
// with the stencil test, for an occlusion query, or as the reference (`scalar`) fragment by
// fragment. `bounds`, where
// given, are the depth bounds of the tile `rect` lies in, which the lanes use and keep.
template <int N, typename FragmentShader>
void rasterize_triangle(const TriangleSetup<N>& t, const PixelRect& rect, const RenderState& state,
                        Framebuffer& fb, FragmentShader& shader, bool scalar = false,
                        DepthBounds* bounds = nullptr) {
  const PixelRect r = t.bounds.intersect(rect);
  if (r.empty()) return;
  const FramebufferPlanes& planes = fb.planes();
  const bool lanes = planes.samples == 1 && !scalar && !state.stencil.enabled &&
                     state.samples_passed == nullptr && !writes_depth(shader);
  if (lanes) {
    if (simd::avx512())
      LanesAvx512<N, FragmentShader>::draw(t, r, rect, state, planes, shader, bounds);
    else if (simd::avx2())
      LanesAvx2<N, FragmentShader>::draw(t, r, rect, state, planes, shader, bounds);
    else
      LanesSse<N, FragmentShader>::draw(t, r, rect, state, planes, shader, bounds);
  } else {
    with_targets(planes, [&](auto single) {
      constexpr bool kSingle = decltype(single)::value;
      if (planes.samples > 1)
        return rasterize_triangle_samples<N, FragmentShader, kSingle>(t, r, state, planes, shader);
      return rasterize_triangle_scalar<N, FragmentShader, kSingle>(t, r, state, planes, shader);
    });
  }
  if (bounds == nullptr) return;
  if (lanes)
    bounds->end_primitive();
  else
    bounds->invalidate();
}

}  // namespace facet::pipeline
