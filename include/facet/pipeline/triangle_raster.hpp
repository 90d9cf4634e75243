// Scan conversion of one set-up triangle inside a rectangle of pixels (a tile, or the whole
// target for the reference path), with the per-fragment operations in GL order: the edge tests,
// the stencil and depth tests (evaluated before the fragment shader, which cannot change depth),
// the shader, the stencil update, blending or the logic op, the colour mask and the writes.
//
// Edge functions are integers stepped exactly from pixel to pixel, and every interpolated value
// is computed from them at the pixel alone, so a pixel's result does not depend on how the
// triangle was traversed: tiles and the reference rasterizer give identical images.
#pragma once

#include "facet/pipeline/blend.hpp"
#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/logic_op.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/stencil.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

// Blending or the logic op, then the colour mask, into one stored pixel.
inline void write_color(const RenderState& state, glm::vec4 out, Rgba8& stored) noexcept {
  if (state.blend.enabled && !state.logic_op) out = blend(state.blend, out, to_vec4(stored));
  Rgba8 c = to_rgba8(out);
  if (state.logic_op) {
    c = {logic_op(*state.logic_op, c.r, stored.r), logic_op(*state.logic_op, c.g, stored.g),
         logic_op(*state.logic_op, c.b, stored.b), logic_op(*state.logic_op, c.a, stored.a)};
  }
  const auto& m = state.color_mask;
  if (m[0] && m[1] && m[2] && m[3]) {
    stored = c;
    return;
  }
  if (m[0]) stored.r = c.r;
  if (m[1]) stored.g = c.g;
  if (m[2]) stored.b = c.b;
  if (m[3]) stored.a = c.a;
}

template <int N, typename FragmentShader>
void rasterize_triangle(const TriangleSetup<N>& t, const PixelRect& rect, const RenderState& state,
                        Framebuffer& fb, FragmentShader& shader) {
  const PixelRect r = t.bounds.intersect(rect);
  if (r.empty()) return;
  const std::int64_t half = kSubpixel / 2;
  const std::int64_t px0 = r.x0 * kSubpixel + half;
  ImageRgba8& color = fb.color();
  DepthImage& depth = fb.depth();
  Fragment<N> frag;
  frag.front_facing = t.front_facing;
  const bool stencil_on = state.stencil.enabled;
  const StencilFace* face = t.front_facing ? &state.stencil.front : &state.stencil.back;
  StencilImage& stencil = fb.stencil();
  for (int y = r.y0; y < r.y1; ++y) {
    const std::int64_t py = y * kSubpixel + half;
    std::int64_t e[3];
    for (int k = 0; k < 3; ++k) e[k] = t.a[k] * px0 + t.b[k] * py + t.c[k];
    Rgba8* color_row = &color(0, y);
    float* depth_row = &depth(0, y);
    std::uint8_t* stencil_row = &stencil(0, y);
    for (int x = r.x0; x < r.x1; ++x) {
      const bool inside =
          (e[0] + t.bias[0]) >= 0 && (e[1] + t.bias[1]) >= 0 && (e[2] + t.bias[2]) >= 0;
      if (inside) {
        const float l1 = static_cast<float>(e[1]) * t.inv_area;
        const float l2 = static_cast<float>(e[2]) * t.inv_area;
        const float z = t.z.at(l1, l2);
        // The stencil and depth tests only read here; their writes wait for the shader, which
        // may discard the fragment. A fragment that fails a test still runs the shader when a
        // stencil operation must record the failure.
        const bool stencil_pass = !stencil_on || stencil_test(*face, stencil_row[x]);
        const bool depth_pass =
            stencil_pass && (!state.depth_test || compare(state.depth_func, z, depth_row[x]));
        const StencilOp op = !stencil_pass ? face->stencil_fail
                             : !depth_pass ? face->depth_fail
                                           : face->depth_pass;
        if (depth_pass || (stencil_on && op != StencilOp::kKeep)) {
          const float q = t.inv_w.at(l1, l2);
          const float w = 1.0f / q;
          for (int i = 0; i < N; ++i) {
            const auto u = static_cast<std::size_t>(i);
            const float v = t.varyings[u].at(l1, l2);
            frag.varyings[u] = t.perspective[u] ? v * w : v;
          }
          frag.frag_coord = {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, z, q};
          glm::vec4 out{0, 0, 0, 1};
          if (shader(frag, out)) {
            if (stencil_on) stencil_row[x] = stencil_apply(op, *face, stencil_row[x]);
            if (depth_pass) {
              if (state.depth_test && state.depth_write) depth_row[x] = z;
              write_color(state, out, color_row[x]);
            }
          }
        }
      }
      for (int k = 0; k < 3; ++k) e[k] += t.a[k] * kSubpixel;
    }
  }
}

}  // namespace facet::pipeline
