// The per-fragment operations in GL order, shared by triangles, lines and points: the stencil
// and depth tests (read before the fragment shader runs, which cannot change depth), the shader,
// then the stencil update, the depth write, and blending or the logic op through the colour mask
// into every colour attachment.
// A fragment that fails a test still runs the shader when a stencil operation must record the
// failure, since a fragment the shader discards changes nothing.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <type_traits>

#include "facet/pipeline/blend.hpp"
#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/logic_op.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/shader.hpp"
#include "facet/pipeline/stencil.hpp"

namespace facet::pipeline {

// Stores the channels of c that the colour mask lets through (writes and clears alike).
inline void store_masked(const std::array<bool, 4>& m, Rgba8 c, Rgba8& stored) noexcept {
  if (m[0] && m[1] && m[2] && m[3]) {
    stored = c;
    return;
  }
  if (m[0]) stored.r = c.r;
  if (m[1]) stored.g = c.g;
  if (m[2]) stored.b = c.b;
  if (m[3]) stored.a = c.a;
}
inline void store_masked(const std::array<bool, 4>& m, glm::vec4 c, glm::vec4& stored) noexcept {
  for (int k = 0; k < 4; ++k) {
    if (m[static_cast<std::size_t>(k)]) stored[k] = c[k];
  }
}

// Blending or the logic op, then the colour mask, into one stored 8-bit pixel.
inline void write_color(const RenderState& state, glm::vec4 out, Rgba8& stored) noexcept {
  if (state.blend.enabled && !state.logic_op) out = blend(state.blend, out, to_vec4(stored));
  Rgba8 c = to_rgba8(out);
  if (state.logic_op) {
    c = {logic_op(*state.logic_op, c.r, stored.r), logic_op(*state.logic_op, c.g, stored.g),
         logic_op(*state.logic_op, c.b, stored.b), logic_op(*state.logic_op, c.a, stored.a)};
  }
  store_masked(state.color_mask, c, stored);
}

// The same into a float pixel: blending without clamping; logic ops do not apply (GL ignores
// them for float buffers).
inline void write_color(const RenderState& state, glm::vec4 out, glm::vec4& stored) noexcept {
  if (state.blend.enabled) out = blend_unclamped(state.blend, out, stored);
  store_masked(state.color_mask, out, stored);
}

// One pixel of a framebuffer, through its planes: depth, stencil and colour of each sample.
// kSingleRgba8 compiles the common case (one RGBA8 attachment) without the attachment loop.
// A rasterizer makes one with of() per primitive and moves it with at(): sample 0's buffers
// are held directly, so that the per-fragment code does not reload them from the planes.
template <bool kSingleRgba8>
struct PixelTarget {
  const FramebufferPlanes* planes = nullptr;
  Rgba8* color0 = nullptr;  // attachment 0, sample 0, when kSingleRgba8
  float* depth0 = nullptr;
  std::uint8_t* stencil0 = nullptr;
  int samples = 1;
  bool d24 = false;
  std::size_t pixel = 0;  // y · width + x

  static PixelTarget of(const FramebufferPlanes& p) noexcept {
    PixelTarget t;
    t.planes = &p;
    if constexpr (kSingleRgba8) t.color0 = static_cast<Rgba8*>(p.color[0][0]);
    t.depth0 = p.depth[0];
    t.stencil0 = p.stencil[0];
    t.samples = p.samples;
    t.d24 = p.d24;
    return t;
  }
  PixelTarget at(std::size_t index) const noexcept {
    PixelTarget t = *this;
    t.pixel = index;
    return t;
  }
  float& depth(int s) const noexcept {
    return s == 0 ? depth0[pixel] : planes->depth[static_cast<std::size_t>(s)][pixel];
  }
  std::uint8_t& stencil(int s) const noexcept {
    return s == 0 ? stencil0[pixel] : planes->stencil[static_cast<std::size_t>(s)][pixel];
  }
  template <typename Output>
  void write(int s, const RenderState& state, const Output& out) const noexcept {
    const auto u = static_cast<std::size_t>(s);
    if constexpr (kSingleRgba8) {
      Rgba8* color = s == 0 ? color0 : static_cast<Rgba8*>(planes->color[0][u]);
      write_color(state, *output_color(out, 0), color[pixel]);
    } else {
      for (int k = 0; k < planes->attachments; ++k) {
        const glm::vec4* c = output_color(out, k);
        if (c == nullptr) break;
        const auto a = static_cast<std::size_t>(k);
        if (planes->formats[a] == ColorFormat::kRgba8)
          write_color(state, *c, static_cast<Rgba8*>(planes->color[a][u])[pixel]);
        else
          write_color(state, *c, static_cast<glm::vec4*>(planes->color[a][u])[pixel]);
      }
    }
  }
};

namespace detail {
// The samples this thread counted for an occlusion query since it last added them.
inline thread_local std::uint64_t counted_samples = 0;
}  // namespace detail

// Adds what this thread counted to the state's occlusion query, at the end of a tile's
// primitives.
inline void add_counted_samples(const RenderState& state) noexcept {
  if (state.samples_passed == nullptr) return;
  state.samples_passed->fetch_add(detail::counted_samples, std::memory_order_relaxed);
  detail::counted_samples = 0;
}

// Calls f(std::true_type) for a framebuffer with one RGBA8 attachment, else f(std::false_type),
// so that a rasterizer's loop is compiled for both kinds of PixelTarget.
template <typename F>
decltype(auto) with_targets(const FramebufferPlanes& planes, F&& f) {
  if (planes.single_rgba8) return f(std::true_type{});
  return f(std::false_type{});
}

// The depth a shader that writes one gives its fragment (writes_depth in shader.hpp), as the
// buffer stores it: clamped to [0, 1] (NaN to 0).
template <int N>
float shader_depth(const Fragment<N>& frag, bool d24) noexcept {
  const float z = frag.frag_coord.z;
  return store_depth(d24, z > 0 ? std::min(z, 1.0f) : 0.0f);
}

// One fragment over a single-sampled pixel whose shader gives its depth: the stencil test, the
// shader, then the depth test on the depth it wrote.
template <int N, typename FragmentShader, typename Prepare, bool kSingle>
inline void process_fragment_late(const RenderState& state, const StencilFace& face,
                                  FragmentShader& shader, Fragment<N>& frag, Prepare&& prepare,
                                  const PixelTarget<kSingle>& target) {
  float& depth = target.depth(0);
  std::uint8_t& stencil = target.stencil(0);
  const bool stencil_on = state.stencil.enabled;
  const bool stencil_pass = !stencil_on || stencil_test(face, stencil);
  if (!stencil_pass && face.stencil_fail == StencilOp::kKeep) return;
  prepare(frag);
  FragmentOutput<FragmentShader, N> out;
  reset_output(out);
  if (!shader(frag, out)) return;
  if (!stencil_pass) {
    stencil = stencil_apply(face.stencil_fail, face, stencil);
    return;
  }
  const float z = shader_depth(frag, target.d24);
  const bool depth_pass = !state.depth_test || compare(state.depth_func, z, depth);
  if (stencil_on)
    stencil = stencil_apply(depth_pass ? face.depth_pass : face.depth_fail, face, stencil);
  if (!depth_pass) return;
  if (state.samples_passed != nullptr) ++detail::counted_samples;
  if (state.depth_test && state.depth_write) depth = z;
  target.write(0, state, out);
}

// One fragment at depth z over a single-sampled pixel. `prepare(frag)` fills in the fragment's
// varyings and coordinates, and is called only when the shader runs.
template <int N, typename FragmentShader, typename Prepare, bool kSingle>
inline void process_fragment(float z, const RenderState& state, const StencilFace& face,
                             FragmentShader& shader, Fragment<N>& frag, Prepare&& prepare,
                             const PixelTarget<kSingle>& target) {
  if (writes_depth(shader))
    return process_fragment_late<N>(state, face, shader, frag, prepare, target);
  z = store_depth(target.d24, z);
  float& depth = target.depth(0);
  std::uint8_t& stencil = target.stencil(0);
  const bool stencil_on = state.stencil.enabled;
  const bool stencil_pass = !stencil_on || stencil_test(face, stencil);
  const bool depth_pass =
      stencil_pass && (!state.depth_test || compare(state.depth_func, z, depth));
  const StencilOp op = !stencil_pass ? face.stencil_fail
                       : !depth_pass ? face.depth_fail
                                     : face.depth_pass;
  if (!depth_pass && !(stencil_on && op != StencilOp::kKeep)) return;
  prepare(frag);
  FragmentOutput<FragmentShader, N> out;
  reset_output(out);
  if (!shader(frag, out)) return;
  if (stencil_on) stencil = stencil_apply(op, face, stencil);
  if (!depth_pass) return;
  if (state.samples_passed != nullptr) ++detail::counted_samples;
  if (state.depth_test && state.depth_write) depth = z;
  target.write(0, state, out);
}

// The same for the covered samples of a multisampled pixel: the tests per sample (each with its
// own depth), the shader once for the pixel if any sample needs it, then the writes per sample.
template <int N, typename FragmentShader, typename Prepare, bool kSingle>
inline void process_samples(std::uint32_t covered, const float* z, const RenderState& state,
                            const StencilFace& face, FragmentShader& shader, Fragment<N>& frag,
                            Prepare&& prepare, const PixelTarget<kSingle>& target) {
  const int count = target.samples;
  const bool stencil_on = state.stencil.enabled;
  bool depth_pass[kMaxSamples];
  StencilOp op[kMaxSamples];
  float zs[kMaxSamples];
  if (writes_depth(shader)) {
    // The shader's depth for every sample: the stencil tests, the shader, the depth tests.
    bool stencil_pass[kMaxSamples];
    bool needed = false;
    for (int i = 0; i < count; ++i) {
      if (!(covered & (1u << i))) continue;
      stencil_pass[i] = !stencil_on || stencil_test(face, target.stencil(i));
      needed = needed || stencil_pass[i] || face.stencil_fail != StencilOp::kKeep;
    }
    if (!needed) return;
    prepare(frag);
    FragmentOutput<FragmentShader, N> out;
    reset_output(out);
    if (!shader(frag, out)) return;
    const float zf = shader_depth(frag, target.d24);
    for (int i = 0; i < count; ++i) {
      if (!(covered & (1u << i))) continue;
      const bool pass =
          stencil_pass[i] && (!state.depth_test || compare(state.depth_func, zf, target.depth(i)));
      if (stencil_on)
        target.stencil(i) = stencil_apply(!stencil_pass[i] ? face.stencil_fail
                                          : pass           ? face.depth_pass
                                                           : face.depth_fail,
                                          face, target.stencil(i));
      if (!pass) continue;
      if (state.samples_passed != nullptr) ++detail::counted_samples;
      if (state.depth_test && state.depth_write) target.depth(i) = zf;
      target.write(i, state, out);
    }
    return;
  }
  bool needed = false;
  for (int i = 0; i < count; ++i) {
    if (!(covered & (1u << i))) continue;
    zs[i] = store_depth(target.d24, z[i]);
    const bool stencil_pass = !stencil_on || stencil_test(face, target.stencil(i));
    depth_pass[i] =
        stencil_pass && (!state.depth_test || compare(state.depth_func, zs[i], target.depth(i)));
    op[i] = !stencil_pass ? face.stencil_fail : !depth_pass[i] ? face.depth_fail : face.depth_pass;
    needed = needed || depth_pass[i] || (stencil_on && op[i] != StencilOp::kKeep);
  }
  if (!needed) return;
  prepare(frag);
  FragmentOutput<FragmentShader, N> out;
  reset_output(out);
  if (!shader(frag, out)) return;
  for (int i = 0; i < count; ++i) {
    if (!(covered & (1u << i))) continue;
    if (stencil_on) target.stencil(i) = stencil_apply(op[i], face, target.stencil(i));
    if (!depth_pass[i]) continue;
    if (state.samples_passed != nullptr) ++detail::counted_samples;
    if (state.depth_test && state.depth_write) target.depth(i) = zs[i];
    target.write(i, state, out);
  }
}

// A fragment covering the given samples of a pixel (bit 0 alone without multisampling), all at
// depth z.
template <int N, typename FragmentShader, typename Prepare, bool kSingle>
inline void process_covered(std::uint32_t covered, float z, const RenderState& state,
                            const StencilFace& face, FragmentShader& shader, Fragment<N>& frag,
                            Prepare&& prepare, const PixelTarget<kSingle>& target) {
  if (target.samples == 1) {
    if (covered & 1u) process_fragment<N>(z, state, face, shader, frag, prepare, target);
    return;
  }
  float zs[kMaxSamples];
  std::fill_n(zs, target.samples, z);
  process_samples<N>(covered, zs, state, face, shader, frag, prepare, target);
}

}  // namespace facet::pipeline
