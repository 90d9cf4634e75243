// The per-fragment operations in GL order, shared by triangles, lines and points: the stencil
// and depth tests (read before the fragment shader runs, which cannot change depth), the shader,
// then the stencil update, the depth write, and blending or the logic op through the colour mask.
// A fragment that fails a test still runs the shader when a stencil operation must record the
// failure, since a fragment the shader discards changes nothing.
#pragma once

#include <cstdint>

#include "facet/pipeline/blend.hpp"
#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/logic_op.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/shader.hpp"
#include "facet/pipeline/stencil.hpp"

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

// One fragment at depth z over the stored colour, depth and stencil values. `prepare(frag)`
// fills in the fragment's varyings and coordinates, and is called only when the shader runs.
template <int N, typename FragmentShader, typename Prepare>
inline void process_fragment(float z, const RenderState& state, const StencilFace& face,
                             FragmentShader& shader, Fragment<N>& frag, Prepare&& prepare,
                             Rgba8& color, float& depth, std::uint8_t& stencil) {
  const bool stencil_on = state.stencil.enabled;
  const bool stencil_pass = !stencil_on || stencil_test(face, stencil);
  const bool depth_pass =
      stencil_pass && (!state.depth_test || compare(state.depth_func, z, depth));
  const StencilOp op = !stencil_pass ? face.stencil_fail
                       : !depth_pass ? face.depth_fail
                                     : face.depth_pass;
  if (!depth_pass && !(stencil_on && op != StencilOp::kKeep)) return;
  prepare(frag);
  glm::vec4 out{0, 0, 0, 1};
  if (!shader(frag, out)) return;
  if (stencil_on) stencil = stencil_apply(op, face, stencil);
  if (!depth_pass) return;
  if (state.depth_test && state.depth_write) depth = z;
  write_color(state, out, color);
}

// The same for the covered samples of a multisampled pixel: the tests per sample (each with its
// own depth), the shader once for the pixel if any sample needs it, then the writes per sample.
template <int N, typename FragmentShader, typename Prepare>
inline void process_samples(int count, std::uint32_t covered, const float* z,
                            const RenderState& state, const StencilFace& face,
                            FragmentShader& shader, Fragment<N>& frag, Prepare&& prepare,
                            Rgba8* const* color, float* const* depth,
                            std::uint8_t* const* stencil) {
  const bool stencil_on = state.stencil.enabled;
  bool depth_pass[8];
  StencilOp op[8];
  bool needed = false;
  for (int i = 0; i < count; ++i) {
    if (!(covered & (1u << i))) continue;
    const bool stencil_pass = !stencil_on || stencil_test(face, *stencil[i]);
    depth_pass[i] =
        stencil_pass && (!state.depth_test || compare(state.depth_func, z[i], *depth[i]));
    op[i] = !stencil_pass ? face.stencil_fail : !depth_pass[i] ? face.depth_fail : face.depth_pass;
    needed = needed || depth_pass[i] || (stencil_on && op[i] != StencilOp::kKeep);
  }
  if (!needed) return;
  prepare(frag);
  glm::vec4 out{0, 0, 0, 1};
  if (!shader(frag, out)) return;
  for (int i = 0; i < count; ++i) {
    if (!(covered & (1u << i))) continue;
    if (stencil_on) *stencil[i] = stencil_apply(op[i], face, *stencil[i]);
    if (!depth_pass[i]) continue;
    if (state.depth_test && state.depth_write) *depth[i] = z[i];
    write_color(state, out, *color[i]);
  }
}

// A fragment of a line or point: one sample, or every sample of a multisampled pixel (lines and
// points cover whole pixels here), all at depth z.
template <int N, typename FragmentShader, typename Prepare>
inline void process_pixel(Framebuffer& fb, int x, int y, float z, const RenderState& state,
                          const StencilFace& face, FragmentShader& shader, Fragment<N>& frag,
                          Prepare&& prepare) {
  const int n = fb.samples();
  if (n == 1) {
    process_fragment<N>(z, state, face, shader, frag, prepare, fb.color()(x, y), fb.depth()(x, y),
                        fb.stencil()(x, y));
    return;
  }
  Rgba8* color[8];
  float* depth[8];
  std::uint8_t* stencil[8];
  float zs[8];
  for (int i = 0; i < n; ++i) {
    color[i] = &fb.color_sample(i)(x, y);
    depth[i] = &fb.depth_sample(i)(x, y);
    stencil[i] = &fb.stencil_sample(i)(x, y);
    zs[i] = z;
  }
  process_samples<N>(n, (1u << n) - 1, zs, state, face, shader, frag, prepare, color, depth,
                     stencil);
}

}  // namespace facet::pipeline
