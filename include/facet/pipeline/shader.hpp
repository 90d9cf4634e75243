// What shaders exchange with the pipeline. A vertex shader is any callable taking a vertex (and
// optionally the instance index) and returning a ShadedVertex<N>: the clip-space position and N
// float varyings. A fragment shader takes a Fragment<N> and writes its colour, returning false
// to discard: either one glm::vec4 (written to every colour attachment, as gl_FragColor) or a
// FragmentColors<M> (colour k to attachment k). Both shaders are template parameters of
// Renderer::draw, so they are inlined into the rasterizer's loops; uniforms are whatever the
// callables capture.
#pragma once

#include <array>
#include <cstdint>
#include <type_traits>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "facet/core/lanes.hpp"

namespace facet::pipeline {

template <int N>
struct ShadedVertex {
  glm::vec4 position{0, 0, 0, 1};  // clip space
  std::array<float, N> varyings{};
};

// How a varying is interpolated across a primitive: perspective-correct (smooth), taken from the
// provoking vertex (flat), or linearly in window space (noperspective).
enum class Interpolation : std::uint8_t { kSmooth, kFlat, kNoPerspective };

template <int N>
struct VaryingLayout {
  std::array<Interpolation, N> modes{};  // all smooth by default
  // Fill in Fragment::ddx and ddy (costs three more interpolations per fragment).
  bool derivatives = false;
};

template <int N>
struct Fragment {
  glm::vec4 frag_coord;  // window x, y at the pixel centre, depth z, and 1/w (gl_FragCoord)
  bool front_facing = true;
  glm::vec2 point_coord{0, 0};  // where in a point the fragment lies, (0, 0) at its top left
  std::array<float, N> varyings{};
  // dFdx and dFdy of each varying when the layout asks for them: the differences across the
  // fragment's 2×2 quad (pixels (x & ~1, y & ~1) to +1 in x and in y), as a GPU computes them
  // (coarse derivatives), from the primitive's interpolation at the quad's pixels.
  std::array<float, N> ddx{}, ddy{};
};

template <int M>
using FragmentColors = std::array<glm::vec4, M>;

namespace detail {

template <typename FS, int N, typename Out>
inline constexpr bool kWrites = std::is_invocable_v<FS&, Fragment<N>&, Out&>;

template <typename FS, int N>
constexpr auto output_of() {
  if constexpr (kWrites<FS, N, glm::vec4>)
    return glm::vec4{};
  else if constexpr (kWrites<FS, N, FragmentColors<2>>)
    return FragmentColors<2>{};
  else if constexpr (kWrites<FS, N, FragmentColors<3>>)
    return FragmentColors<3>{};
  else if constexpr (kWrites<FS, N, FragmentColors<4>>)
    return FragmentColors<4>{};
  else if constexpr (kWrites<FS, N, FragmentColors<8>>)
    return FragmentColors<8>{};
  else
    return FragmentColors<1>{};
}

}  // namespace detail

// What fragment shader FS writes for a Fragment<N>.
template <typename FS, int N>
using FragmentOutput = decltype(detail::output_of<std::remove_cvref_t<FS>, N>());

// The colour an output gives attachment k, or null when it has none for it.
inline const glm::vec4* output_color(const glm::vec4& out, int) noexcept {
  return &out;
}
template <std::size_t M>
const glm::vec4* output_color(const FragmentColors<M>& out, int k) noexcept {
  return k < static_cast<int>(M) ? &out[static_cast<std::size_t>(k)] : nullptr;
}

// The output a shader starts from: opaque black.
inline void reset_output(glm::vec4& out) noexcept {
  out = {0, 0, 0, 1};
}
template <std::size_t M>
void reset_output(FragmentColors<M>& out) noexcept {
  out.fill({0, 0, 0, 1});
}

// A fragment shader may also shade a batch of up to kFragmentBatch fragments of one triangle:
//
//   void shade_batch(const Fragment<N>* fragments, int count, glm::vec4* colors) const;
//
// writing one colour per fragment and discarding none. Filled triangles without multisampling
// or the stencil test then run the depth test on each fragment first and the shader over
// batches of those that pass, which lets it work on several fragments with SIMD lanes. Its
// results must equal operator()'s for each fragment alone (the simplest way: operator() shades
// a batch of one).
inline constexpr int kFragmentBatch = 8;

template <typename FS, int N>
concept BatchFragmentShader = requires(const FS& fs, const Fragment<N>* f, glm::vec4* c) {
  fs.shade_batch(f, 1, c);
};

// The fragments at consecutive pixels of one row of a triangle, one per lane of V (simd::F4 or
// simd::F8): gl_FragCoord and the varyings, lane by lane. Lanes outside the triangle or failing
// the depth test carry values too (the plane equations' values there, possibly infinite); their
// colours are not written, and `live` says which they are not (bit i for lane i), for shaders
// whose work goes lane by lane. The lanes start at an even column, so lanes 2j and 2j + 1 are
// the two columns of a 2×2 quad; with the layout's derivatives on, ddx and ddy are each lane's
// Fragment::ddx and ddy.
template <int N, typename V>
struct FragmentLanes {
  V x, y, z, inv_w;  // gl_FragCoord
  std::array<V, N> varyings;
  std::array<V, N> ddx, ddy;  // with derivatives on, for the shader's lane_derivatives()
  unsigned live = 0;
  bool front_facing = true;
};

template <typename V>
struct ColorLanes {
  V r, g, b, a;
};

// A fragment shader may shade lanes instead of (or as well as) batches:
//
//   template <typename V> void shade_lanes(const FragmentLanes<N, V>& f, ColorLanes<V>& c) const;
//
// for V = simd::F4 and simd::F8, discarding none; the single-sampled
// rasterizer then interpolates, shades and writes whole lanes at once. As with batches, its
// results must equal operator()'s for each fragment alone: the same IEEE operations in every lane
// (simd's helpers have scalar overloads for exactly that).
template <typename FS, int N>
concept LaneFragmentShader = requires(const FS& fs, const FragmentLanes<N, simd::F4>& f4,
                                      ColorLanes<simd::F4>& c4,
                                      const FragmentLanes<N, simd::F8>& f8,
                                      ColorLanes<simd::F8>& c8) {
  fs.shade_lanes(f4, c4);
  fs.shade_lanes(f8, c8);
};

template <int N>
struct TriangleSetup;

// One chunk of a triangle's fragments for shade_chunks below: the lanes of a row from pixel
// (x, y) on (x even), their barycentrics and window depths, the lanes in the triangle that pass
// the depth test in `live`.
template <typename V>
struct ChunkLanes {
  V l1, l2, z;
  int x = 0, y = 0;
  unsigned live = 0;
};

// A lane shader may also shade a small triangle's chunks all at once, once the rasterizer has
// found them:
//
//   template <typename V>
//   void shade_chunks(const TriangleSetup<N>& t, const ChunkLanes<V>* chunks, int count,
//                     ColorLanes<V>* colors) const;
//
// giving each chunk the colours shade_lanes would give its FragmentLanes (the varyings
// varying_at gives, gl_FragCoord's x and y at the pixel centres and w the interpolated 1/w).
// The small triangles' path (lane_raster.hpp) then finds a triangle's chunks with nothing but
// the rasterizer's own values in registers, writes their depths, calls the shader once and
// writes their colours: for a shader that is a call away (a JIT's code, its inputs laid out in
// memory first) rather than inlined, one call and one layout of its state per triangle instead
// of per chunk, and a rasterizer loop that need not keep its state across a call.
template <typename FS, int N>
concept ChunkFragmentShader = requires(const FS& fs, const TriangleSetup<N>& t,
                                       const ChunkLanes<simd::F4>* k4, ColorLanes<simd::F4>* c4,
                                       const ChunkLanes<simd::F8>* k8, ColorLanes<simd::F8>* c8) {
  fs.shade_chunks(t, k4, 1, c4);
  fs.shade_chunks(t, k8, 1, c8);
};

// A lane shader may name the varyings it takes derivatives of, as bits (varying u → bit u):
//
//   static constexpr unsigned kLaneDerivatives = …;
//
// and the rasterizer then fills in FragmentLanes::ddx and ddy for those alone (interpolating
// the others on the quad's other row too would be work thrown away). Without it, all of them.
template <typename FS, int N>
constexpr unsigned lane_derivatives() noexcept {
  if constexpr (requires { FS::kLaneDerivatives; })
    return FS::kLaneDerivatives;
  else
    return N >= 32 ? ~0u : (1u << N) - 1;
}

// A lane shader whose shading costs less than a mispredicted branch (a few interpolations, no
// texture fetches) may say so:
//
//   static constexpr bool kCheapLanes = true;
//
// and the small triangles' path (lane_raster.hpp) then shades every covered chunk and lets the
// depth test's mask keep the pixels it writes, instead of first branching on whether any lane
// passed. Under random depths that branch is a coin toss the predictor loses, and each miss
// costs the whole chain from edges to depth test: 100,000 10-pixel triangles draw 12% faster.
template <typename FS>
constexpr bool cheap_lanes() noexcept {
  if constexpr (requires { FS::kCheapLanes; })
    return FS::kCheapLanes;
  else
    return false;
}

// A fragment shader may replace its fragment's depth (GLSL's gl_FragDepth), saying so with
//
//   bool writes_depth() const;
//
// Where that returns true, operator() leaves the depth in frag_coord.z, and the pipeline runs
// the shader before the depth test (fragment by fragment, never over lanes) and tests and
// writes that depth, clamped to [0, 1], instead of the interpolated one.
template <typename FS>
bool writes_depth(const FS& fs) noexcept {
  if constexpr (requires { fs.writes_depth(); })
    return fs.writes_depth();
  else
    return false;
}

}  // namespace facet::pipeline
