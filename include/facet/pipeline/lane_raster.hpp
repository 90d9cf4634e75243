// Scan conversion in SIMD lanes: the single-sampled path for triangles without the stencil
// test.
//
// Each row of the triangle's pixels is visited in chunks of four or eight pixels (the lanes of
// simd::F4 or simd::F8) aligned to multiples of that width. For every lane of a chunk: the three
// edge functions, exactly (integers held in doubles, whose magnitudes stay far below 2⁵³), the
// coverage test with the top-left rule, the barycentrics and depth computed as the scalar code
// computes them (the float of the integer edge value times 1/area), and the depth test. The
// lanes that pass then go to one of three consumers, chosen by what the shader offers:
//
//   - a lane shader (LaneFragmentShader): varyings interpolated, shaded and written in lanes,
//     the colour converted to 8 bits in lanes; with derivatives, the varyings are interpolated
//     on both rows of the chunk's 2×2 quads as well and differenced across them;
//   - a batch shader (BatchFragmentShader): the passing fragments gathered into batches;
//   - any other shader: fragment by fragment, as the scalar rasterizer does.
//
// Every lane performs the same IEEE operations, in the same order, as the scalar code of
// triangle_setup.hpp and fragment_operations.hpp, so the image is identical for either lane
// width and to the reference rasterizer's. A chunk reads and writes the buffers with vector
// loads and stores only when all its pixels lie inside `owned` (the tile the calling thread
// draws), so no thread touches another's pixels.
//
// With the tile's DepthBounds, a LESS or LEQUAL depth test first asks, once per triangle and
// 8×8 block, whether the block's stored depths leave any of the triangle's pixels there a chance
// (depth_bounds.hpp); the chunks of a block that leaves none are skipped.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "facet/core/lanes.hpp"
#include "facet/pipeline/depth_bounds.hpp"
#include "facet/pipeline/fragment_operations.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

namespace detail {

template <typename V>
struct LaneTypes;
template <>
struct LaneTypes<simd::F4> {
  using Half = float __attribute__((vector_size(8)));
  using HalfDouble = double __attribute__((vector_size(16)));
  using Unsigned = std::uint32_t __attribute__((vector_size(16)));
};
template <>
struct LaneTypes<simd::F8> {
  using Half = simd::F4;
  using HalfDouble = double __attribute__((vector_size(32)));
  using Unsigned = std::uint32_t __attribute__((vector_size(32)));
};

// The float of the exact integers e + steps, lanes 0 to kW − 1: each half in doubles of the
// machine's width (exact below 2⁵³), rounded once to float, as a scalar int64 → float is.
template <typename V, typename H>
FACET_LANE_INLINE V edge_lanes(double e, H lo, H hi) noexcept {
  using Half = typename LaneTypes<V>::Half;
  const Half a = __builtin_convertvector(e + lo, Half), b = __builtin_convertvector(e + hi, Half);
  if constexpr (simd::kWidth<V> == 8)
    return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
  else
    return __builtin_shufflevector(a, b, 0, 1, 2, 3);
}

// The depth functions the lanes are compiled for, each on its own (the common ones: LESS and
// LEQUAL, which also cull by the depth bounds, and ALWAYS, for draws without the depth test),
// and kAnyCompare for the others, chosen per triangle from the state. Compiling each function
// apart multiplies the lanes' code by their number, for every shader and SIMD form.
inline constexpr auto kAnyCompare = static_cast<CompareFunc>(-1);

// For kAnyCompare: a function as the lanes where incoming < stored, == and > it selects, and
// whether it is the complement of those (NOTEQUAL: neither equal nor unordered; ALWAYS). A NaN
// compares false all three ways, so only the complemented functions pass it, as compare()
// does.
template <typename V>
struct CompareSelect {
  simd::Mask<V> less{}, equal{}, greater{}, invert{};
};
template <typename V>
FACET_LANE_INLINE CompareSelect<V> compare_select(CompareFunc f) noexcept {
  using C = CompareFunc;
  const simd::Mask<V> all = simd::Mask<V>{} - 1;
  CompareSelect<V> s;
  if (f == C::kLess || f == C::kLessEqual) s.less = all;
  if (f == C::kEqual || f == C::kLessEqual || f == C::kNotEqual || f == C::kGreaterEqual)
    s.equal = all;
  if (f == C::kGreater || f == C::kGreaterEqual) s.greater = all;
  if (f == C::kNotEqual || f == C::kAlways) s.invert = all;
  return s;
}

template <CompareFunc F, typename V>
FACET_LANE_INLINE simd::Mask<V> compare_lanes(V incoming, V stored,
                                              const CompareSelect<V>& any) noexcept {
  using I = simd::Mask<V>;
  if constexpr (F == kAnyCompare)
    return (((incoming < stored) & any.less) | ((incoming == stored) & any.equal) |
            ((incoming > stored) & any.greater)) ^
           any.invert;
  if constexpr (F == CompareFunc::kLess) return incoming < stored;
  if constexpr (F == CompareFunc::kLessEqual) return incoming <= stored;
  if constexpr (F == CompareFunc::kAlways) return I{} - 1;
  return I{};
}

// to_rgba8 of each lane: clamped to [0, 1] (NaN to 0), scaled and rounded to nearest, ties to
// even (round_to_even, framebuffer.hpp).
template <typename V>
FACET_LANE_INLINE simd::Mask<V> to_unorm8(V v) noexcept {
  v = simd::clamp01(v);                     // NaN to 0
  constexpr float kUnitsOnly = 8388608.0f;  // 2²³
  return __builtin_convertvector((v * 255.0f + kUnitsOnly) - kUnitsOnly, simd::Mask<V>);
}

// The colours of every lane as 8-bit RGBA, packed as the bytes r, g, b, a of a little-endian
// word.
template <typename V>
FACET_LANE_INLINE typename LaneTypes<V>::Unsigned pack_rgba8(const ColorLanes<V>& c) noexcept {
  using U = typename LaneTypes<V>::Unsigned;
  return reinterpret_cast<U>(to_unorm8(c.r)) | (reinterpret_cast<U>(to_unorm8(c.g)) << 8) |
         (reinterpret_cast<U>(to_unorm8(c.b)) << 16) | (reinterpret_cast<U>(to_unorm8(c.a)) << 24);
}

inline bool plain_color_write(const RenderState& s) noexcept {
  const auto& m = s.color_mask;
  return !s.blend.enabled && !s.logic_op && m[0] && m[1] && m[2] && m[3];
}

// Whether every edge function's magnitude stays below 2²⁹ at the pixel centres of columns
// [x0, x1) and rows [y0, y1): the extremes of a linear function over a rectangle are at its
// corners, E(x0, y0) plus none, one or both of a·width and b·height. Then the values, and their
// differences across a chunk, fit 32-bit integers.
template <int N>
FACET_LANE_INLINE bool edges_fit_int32(const TriangleSetup<N>& t, int x0, int x1, int y0,
                                       int y1) noexcept {
  constexpr std::int64_t kLimit = std::int64_t{1} << 29;
  const std::int64_t px = x0 * kSubpixel + kSubpixel / 2, py = y0 * kSubpixel + kSubpixel / 2;
  const std::int64_t w = (x1 - 1 - x0) * kSubpixel, h = (y1 - 1 - y0) * kSubpixel;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t e = t.a[k] * px + t.b[k] * py + t.c[k];
    const std::int64_t across = t.a[k] * w, down = t.b[k] * h;
    const std::int64_t most =
        e + std::max<std::int64_t>(across, 0) + std::max<std::int64_t>(down, 0);
    const std::int64_t least =
        e + std::min<std::int64_t>(across, 0) + std::min<std::int64_t>(down, 0);
    if (most >= kLimit || least <= -kLimit) return false;
  }
  return true;
}

// The three edge functions at a chunk's lanes in 32-bit integers, or their steps or thresholds:
// named members rather than an array, so that they stay in registers through the chunk loop.
template <typename I>
struct EdgeLanes32 {
  I e0, e1, e2;

  // f(k) for edge k.
  template <typename F>
  FACET_LANE_INLINE static EdgeLanes32 of(F&& f) noexcept {
    return {f(0), f(1), f(2)};
  }
  FACET_LANE_INLINE EdgeLanes32 operator+(const EdgeLanes32& d) const noexcept {
    return {e0 + d.e0, e1 + d.e1, e2 + d.e2};
  }
  FACET_LANE_INLINE EdgeLanes32 operator*(std::int32_t n) const noexcept {
    return {e0 * n, e1 * n, e2 * n};
  }
  // The lanes where every edge exceeds its threshold.
  FACET_LANE_INLINE I above(const EdgeLanes32& threshold) const noexcept {
    return (e0 > threshold.e0) & (e1 > threshold.e1) & (e2 > threshold.e2);
  }
};

// The fragments a batch shader is given, gathered as they pass the depth test (nothing for
// other shaders: a triangle's setup should not pay for constructing them).
template <int N, bool kOn>
struct Batches {};
template <int N>
struct Batches<N, true> {
  struct Candidate {
    int x, y;
    float l1, l2, z, stored;
    std::size_t pixel;
  };
  std::array<Candidate, kFragmentBatch> candidates;
  std::array<Fragment<N>, kFragmentBatch> fragments;
  std::array<glm::vec4, kFragmentBatch> colors;
  int pending = 0;
};

// varyings_at in every lane: the varyings at barycentrics (λ1, λ2), smooth ones divided back by
// the interpolated 1/w, which is returned.
// (Only the varyings whose bits are set in kOnly.)
template <int N, typename V, unsigned kOnly = ~0u>
FACET_LANE_INLINE V varyings_lanes(const TriangleSetup<N>& t, V l1, V l2,
                                   std::type_identity_t<std::array<V, N>>& out) noexcept {
  const V q = t.inv_w.at(l1, l2);
  const V w = 1.0f / q;
#pragma GCC unroll 32
  for (std::size_t u = 0; u < static_cast<std::size_t>(N); ++u) {
    if (((kOnly >> u) & 1) == 0) continue;
    out[u] = varying_at(t, u, l1, l2, w);
  }
  return q;
}

// Each lane's 2×2-quad partner in the quad's left column (lanes 0, 0, 2, 2, …) or, with kRight,
// in its right one (1, 1, 3, 3, …).
template <bool kRight, typename V>
FACET_LANE_INLINE V quad_column(V v) noexcept {
  constexpr int c = kRight ? 1 : 0;
  if constexpr (simd::kWidth<V> == 8)
    return __builtin_shufflevector(v, v, c, c, 2 + c, 2 + c, 4 + c, 4 + c, 6 + c, 6 + c);
  else
    return __builtin_shufflevector(v, v, c, c, 2 + c, 2 + c);
}

template <typename T>
FACET_LANE_INLINE T load_lanes(const void* p) noexcept {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename T>
FACET_LANE_INLINE void store_lanes(void* p, const T& v) noexcept {
  std::memcpy(p, &v, sizeof v);
}

// A chunk's fragments for a lane shader: position, depth, and the varyings at barycentrics
// (λ1, λ2), in the lanes `live` marks (ddx and ddy left for the callers that take derivatives).
template <int N, typename V>
FACET_LANE_INLINE void fragment_lanes(const TriangleSetup<N>& t, unsigned live, simd::Mask<V> x,
                                      int y, V z, V l1, V l2, FragmentLanes<N, V>& f) noexcept {
  f.front_facing = t.front_facing;
  f.live = live;
  f.x = simd::detail::to_float(x) + 0.5f;
  f.y = V{} + (static_cast<float>(y) + 0.5f);
  f.z = z;
  f.inv_w = varyings_lanes(t, l1, l2, f.varyings);
}

// A whole chunk's plain colour write to the RGBA8 attachment, and its depth write: the lanes in
// `pass` take the shaded colours and the depths `z`, the others keep what they hold (`held`, the
// depths read before). The colours held are read before the depths are written: the two planes'
// pixels often lie a multiple of 4 KiB apart, and a load behind a store to such an address
// waits for it.
template <typename V>
FACET_LANE_INLINE void write_chunk(const ColorLanes<V>& shaded, simd::Mask<V> pass, V z, V held,
                                   bool write_depth, float* depth, Rgba8* color) noexcept {
  using U = typename LaneTypes<V>::Unsigned;
  const U old = load_lanes<U>(color);
  if (write_depth) store_lanes(depth, simd::select(pass, z, held));
  const U m = reinterpret_cast<U>(pass);
  store_lanes(color, (pack_rgba8(shaded) & m) | (old & ~m));
}

// The most rows the small triangles' path takes.
inline constexpr int kSmallRows = 16;

// The small triangles' path: a box in the tile of at most three chunks' columns and kSmallRows
// rows, every chunk inside the tile, edges on the 32-bit path, a lane shader without derivatives
// writing plain colours to the single RGBA8 attachment (rasterize_triangle_lanes below chooses
// it). The same values as the general path, with less to do per chunk: each edge is held plus
// its bias, E_k + bias_k, whose sign bit is clear exactly where the pixel is covered, so one OR
// of the three gives the coverage; every load and store is a vector one; a cheap shader's
// chunks are shaded without a branch on the depth test (cheap_lanes, shader.hpp); and a chunk
// shader's (ChunkFragmentShader) are gathered, also without one, and shaded all together after
// the box's last row.
// Returns false, having drawn nothing, where the edges at the box's chunks do not fit 32 bits
// (edges_fit_int32, over those chunks alone; a compact triangle's always fit).
template <typename V, CompareFunc kFunc, int N, typename FragmentShader>
FACET_LANE_INLINE bool rasterize_small_lanes(const TriangleSetup<N>& t, const PixelRect& r,
                                             int cx_first, const RenderState& state,
                                             const FramebufferPlanes& planes,
                                             FragmentShader& shader, DepthBounds* bounds) {
  using I = simd::Mask<V>;
  using Edges32 = EdgeLanes32<I>;
  constexpr int kW = simd::kWidth<V>;
  const int chunks = (r.x1 - cx_first + kW - 1) / kW;  // at most three
  // (Over the chunks, and the lanes the steps past the last chunk and the last row reach.)
  if (!t.compact && !edges_fit_int32(t, cx_first, cx_first + (chunks + 1) * kW, r.y0, r.y1 + 1))
    return false;
  const bool write_depth = state.depth_test && state.depth_write;
  if (bounds != nullptr && write_depth) bounds->wrote(r);
  const CompareSelect<V> any_compare = compare_select<V>(state.depth_func);
  const I lane_i = simd::lane_index<I>();
  // The edges at the lanes of row r.y0's first chunk, and their steps to the next chunk and to
  // the next row.
  const std::int64_t px = cx_first * kSubpixel + kSubpixel / 2;
  const std::int64_t py = r.y0 * kSubpixel + kSubpixel / 2;
  // (Plain loops, not Edges32::of's lambdas: GCC's UBSan at -O1 reports their closure as a null
  // pointer here.)
  I first[3], step_across[3], step_down[3];
  for (int k = 0; k < 3; ++k) {
    first[k] = lane_i * static_cast<std::int32_t>(t.a[k] * kSubpixel) +
               static_cast<std::int32_t>(t.a[k] * px + t.b[k] * py + t.c[k] + t.bias[k]);
    step_across[k] = I{} + static_cast<std::int32_t>(t.a[k] * kSubpixel * kW);
    step_down[k] = I{} + static_cast<std::int32_t>(t.b[k] * kSubpixel);
  }
  Edges32 row_edges{first[0], first[1], first[2]};
  const Edges32 across{step_across[0], step_across[1], step_across[2]};
  const Edges32 down{step_down[0], step_down[1], step_down[2]};
  const I bias1 = I{} + t.bias[1], bias2 = I{} + t.bias[2];
  I off_columns[3]{};  // −1 in the lanes of each chunk of a row outside the box's columns
  for (int c = 0; c < chunks; ++c) {
    const I x = cx_first + c * kW + lane_i;
    off_columns[c] = (x < r.x0) | (x >= r.x1);
  }
  float* const depth = planes.depth[0];
  Rgba8* const color = static_cast<Rgba8*>(planes.color[0][0]);
  // The chunks' fragments, whose ddx and ddy stay zero (no derivatives here): zeroed once, not
  // with the whole fragment for every chunk.
  FragmentLanes<N, V> f;
  f.ddx.fill(V{});
  f.ddy.fill(V{});
  // A chunk shader's chunks, each with its pixel and the lanes written, shaded after the loop.
  constexpr bool kChunks = ChunkFragmentShader<FragmentShader, N>;
  constexpr int kMaxChunks = 3 * kSmallRows;
  struct Written {
    std::size_t pixel;
    I pass;
  };
  [[maybe_unused]] std::array<ChunkLanes<V>, kChunks ? kMaxChunks : 0> chunk;
  [[maybe_unused]] std::array<Written, kChunks ? kMaxChunks : 0> written;
  int found = 0;
  for (int y = r.y0; y < r.y1; ++y, row_edges = row_edges + down) {
    const std::size_t row = static_cast<std::size_t>(y) * planes.width;
    Edges32 e = row_edges;
    for (int c = 0; c < chunks; ++c, e = e + across) {
      // (The coverage and depth tests as lane bits, a lane's sign bit set where an edge or the
      // box leaves it out; the lanes' mask only for the chunks that pass.)
      const I outside = e.e0 | e.e1 | e.e2 | off_columns[c];
      const unsigned covered = ~simd::lane_bits(outside) & ((1u << kW) - 1);
      if (covered == 0) continue;
      const V l1 = simd::detail::to_float(e.e1 - bias1) * t.inv_area;
      const V l2 = simd::detail::to_float(e.e2 - bias2) * t.inv_area;
      const V z = t.z.f0 + l1 * t.z.d1 + l2 * t.z.d2 + t.depth_offset;
      const V stored = planes.d24 ? store_depth24(z) : z;
      const int cx = cx_first + c * kW;
      const std::size_t pixel = row + static_cast<std::size_t>(cx);
      V held{};
      if (kFunc != CompareFunc::kAlways || write_depth) held = load_lanes<V>(depth + pixel);
      const I depth_pass = compare_lanes<kFunc>(stored, held, any_compare);
      const unsigned bits = covered & simd::lane_bits(depth_pass);
      const I pass = ~(outside >> 31) & depth_pass;
      if constexpr (kChunks) {
        // (Kept without a branch: a chunk whose lanes all fail writes its depths back unchanged
        // and is overwritten by the next.)
        if (write_depth) store_lanes(depth + pixel, simd::select(pass, stored, held));
        const auto k = static_cast<std::size_t>(found);
        chunk[k] = {l1, l2, z, cx, y, bits};
        written[k] = {pixel, pass};
        found += bits != 0;
      } else {
        if (!cheap_lanes<FragmentShader>() && bits == 0) continue;
        fragment_lanes(t, bits, cx + lane_i, y, z, l1, l2, f);
        ColorLanes<V> shaded{};
        shader.shade_lanes(f, shaded);
        write_chunk(shaded, pass, stored, held, write_depth, depth + pixel, color + pixel);
      }
    }
  }
  if constexpr (kChunks) {
    if (found == 0) return true;
    std::array<ColorLanes<V>, kMaxChunks> shaded;
    shader.shade_chunks(t, chunk.data(), found, shaded.data());
    using U = typename LaneTypes<V>::Unsigned;
    for (std::size_t k = 0; k < static_cast<std::size_t>(found); ++k) {
      Rgba8* const at = color + written[k].pixel;
      const U m = reinterpret_cast<U>(written[k].pass);
      store_lanes(at, (pack_rgba8(shaded[k]) & m) | (load_lanes<U>(at) & ~m));
    }
  }
  return true;
}

// A shaded chunk of the general path: the lanes of `pass` (`bits`) from `pixel` on, their depths
// (`stored`, the depths read before `held`), and whether the chunk lies wholly in the tile.
template <typename V>
struct ShadedChunk {
  simd::Mask<V> pass;
  V stored, held;
  std::size_t pixel;
  unsigned bits;
  bool full;
};

// Where the general path writes a shaded chunk, and how.
template <typename V, CompareFunc kFunc, bool kSingle>
struct ChunkWrites {
  float* depth;
  Rgba8* color;
  PixelTarget<kSingle> base;
  const RenderState* state;
  bool write_depth, plain;

  // Its colours c in the lanes that pass, through the fragment operations, and its depths.
  FACET_LANE_INLINE void write(const ColorLanes<V>& c, ShadedChunk<V> k) const {
    if (k.full) {
      if constexpr (kFunc == CompareFunc::kAlways) {
        if (write_depth) k.held = load_lanes<V>(depth + k.pixel);
      }
      if (plain) {
        write_chunk(c, k.pass, k.stored, k.held, write_depth, depth + k.pixel, color + k.pixel);
        return;
      }
      if (write_depth) store_lanes(depth + k.pixel, simd::select(k.pass, k.stored, k.held));
    }
    for (unsigned bits = k.bits; bits != 0; bits &= bits - 1) {
      const int i = __builtin_ctz(bits);
      const std::size_t p = k.pixel + static_cast<std::size_t>(i);
      if (!k.full && write_depth) depth[p] = k.stored[i];
      base.at(p).write(0, *state, glm::vec4(c.r[i], c.g[i], c.b[i], c.a[i]));
    }
  }
};

// A chunk shader's chunks of one triangle waiting to be shaded, and then written (nothing
// without kOn: a lane shader's setup should not pay for constructing them).
template <typename V, bool kOn>
struct PendingChunks {};
template <typename V>
struct PendingChunks<V, true> {
  static constexpr int kMax = 16;
  std::array<ChunkLanes<V>, kMax> chunks;
  std::array<ShadedChunk<V>, kMax> writes;
  int count = 0;

  // Adds a chunk; true once there are kMax.
  FACET_LANE_INLINE bool add(const ChunkLanes<V>& c, const ShadedChunk<V>& w) {
    chunks[static_cast<std::size_t>(count)] = c;
    writes[static_cast<std::size_t>(count)] = w;
    return ++count == kMax;
  }
  template <int N, typename FragmentShader, CompareFunc kFunc, bool kSingle>
  FACET_LANE_INLINE void shade(const TriangleSetup<N>& t, const FragmentShader& shader,
                               const ChunkWrites<V, kFunc, kSingle>& out) {
    if (count == 0) return;
    std::array<ColorLanes<V>, kMax> c;
    shader.shade_chunks(t, chunks.data(), count, c.data());
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) out.write(c[k], writes[k]);
    count = 0;
  }
};

}  // namespace detail

template <typename V, CompareFunc kFunc, int N, typename FragmentShader, bool kSingle>
FACET_LANE_INLINE void rasterize_triangle_lanes(const TriangleSetup<N>& t, const PixelRect& r,
                                                const PixelRect& owned, const RenderState& state,
                                                const FramebufferPlanes& planes,
                                                FragmentShader& shader, DepthBounds* bounds) {
  using I = simd::Mask<V>;
  using H = typename detail::LaneTypes<V>::HalfDouble;
  constexpr int kW = simd::kWidth<V>;
  constexpr bool kLaneShader = LaneFragmentShader<FragmentShader, N>;
  constexpr bool kBatchShader = BatchFragmentShader<FragmentShader, N>;

  // Edge k at lane i of a chunk: the chunk's first value plus i·a_k·256. A pixel is covered
  // when E_k + bias_k ≥ 0. Where every |E| the chunks can meet stays below 2²⁹ (triangles up to
  // some 4,000 pixels² in area), in 32-bit integer lanes; elsewhere in doubles, then rounded to
  // float, which keeps E's sign and zero: float(E) ≥ 0 for bias 0, float(E) ≥ ½ for bias −1.
  // Either way float(E) is what the scalar int64 → float conversion gives.
  // With derivatives, a lane shader also needs the edges on the other row of each pixel's quad.
  const bool quads = kLaneShader && t.derivatives;
  const int cx_first = r.x0 - r.x0 % kW;  // r.x0 ≥ 0
  // Rows of a triangle more than two chunks wide are bounded by the edges' crossings.
  const bool wide = r.x1 - r.x0 > 2 * kW;
  // Small triangles (boxes in the tile of at most 2·kW columns and kSmallRows rows, on the
  // 32-bit path) step their edges down the box by vector adds alone, without each row's scalar
  // start values.
  constexpr int kSmallRows = detail::kSmallRows;
  const bool small_box = !wide && r.y1 - r.y0 <= kSmallRows;
  if constexpr (kLaneShader && kSingle) {
    const int chunks_end = cx_first + (r.x1 - cx_first + kW - 1) / kW * kW;
    if (small_box && !quads && detail::plain_color_write(state) && cx_first >= owned.x0 &&
        chunks_end <= owned.x1 &&
        detail::rasterize_small_lanes<V, kFunc>(t, r, cx_first, state, planes, shader, bounds)) {
      return;
    }
  }
  // (Columns from a chunk before the first to two past the box, rows one either side with
  // quads: within a compact triangle's reach.)
  const bool narrow = t.compact || detail::edges_fit_int32(t, cx_first - kW, r.x1 + 2 * kW,
                                                           r.y0 - quads, r.y1 + quads);
  const bool small = narrow && small_box;
  const I lane_i = simd::lane_index<I>();
  // The steps across a chunk's lanes and from chunk to chunk, of the path taken: in doubles, or
  // in 32-bit lanes with the coverage threshold (covered iff E > above32).
  using Edges32 = detail::EdgeLanes32<I>;
  Edges32 steps32{}, chunk_step32{}, above32{};
  if (narrow) {
    steps32 =
        Edges32::of([&](int k) { return lane_i * static_cast<std::int32_t>(t.a[k] * kSubpixel); });
    chunk_step32 = Edges32::of(
        [&](int k) { return I{} + static_cast<std::int32_t>(t.a[k] * kSubpixel * kW); });
    above32 = Edges32::of([&](int k) { return I{} + static_cast<std::int32_t>(-1 - t.bias[k]); });
  }
  H steps_lo[3]{}, steps_hi[3]{};
  double chunk_step[3]{}, inv_step[3]{};
  float threshold[3]{};
  for (int k = 0; k < 3; ++k) {
    const std::int64_t step = t.a[k] * kSubpixel;
    if (!narrow) {
      const H half_lanes = simd::lane_index<H>();
      const auto d = static_cast<double>(step);
      steps_lo[k] = half_lanes * d;
      steps_hi[k] = (half_lanes + kW / 2) * d;
      chunk_step[k] = d * kW;
      threshold[k] = t.bias[k] == 0 ? 0.0f : 0.5f;
    }
    inv_step[k] = step != 0 && wide ? 1.0 / static_cast<double>(step) : 0.0;
  }
  const bool write_depth = state.depth_test && state.depth_write;
  const detail::CompareSelect<V> any_compare = detail::compare_select<V>(state.depth_func);
  const bool plain = kSingle && detail::plain_color_write(state);
  const auto base = PixelTarget<kSingle>::of(planes);
  float* const depth = planes.depth[0];
  Rgba8* const color = static_cast<Rgba8*>(planes.color[0][0]);
  const std::int64_t half = kSubpixel / 2;

  // Batches for a batch shader (candidates that passed the depth test, written on flush).
  detail::Batches<N, kBatchShader> batches;
  const auto flush = [&] {
    if constexpr (kBatchShader) {
      for (int i = 0; i < batches.pending; ++i) {
        const auto& c = batches.candidates[static_cast<std::size_t>(i)];
        Fragment<N>& f = batches.fragments[static_cast<std::size_t>(i)];
        f.front_facing = t.front_facing;
        interpolate(t, c.x, c.y, c.l1, c.l2, c.z, f);
      }
      shader.shade_batch(batches.fragments.data(), batches.pending, batches.colors.data());
      for (int i = 0; i < batches.pending; ++i) {
        const auto& c = batches.candidates[static_cast<std::size_t>(i)];
        if (write_depth) depth[c.pixel] = c.stored;
        base.at(c.pixel).write(0, state, batches.colors[static_cast<std::size_t>(i)]);
      }
      batches.pending = 0;
    }
  };
  Fragment<N> frag;
  frag.front_facing = t.front_facing;
  // A lane shader's chunks: each member filled in per chunk, ddx and ddy only with derivatives
  // (zero without them, as for a fragment).
  [[maybe_unused]] FragmentLanes<N, V> f;
  if constexpr (kLaneShader) {
    f.ddx.fill(V{});
    f.ddy.fill(V{});
  }
  const detail::ChunkWrites<V, kFunc, kSingle> writes{depth,  color,       base,
                                                      &state, write_depth, plain};
  // A chunk shader's chunks without quads (ChunkFragmentShader), shaded some at a time and then
  // written: pixels of one triangle, so that writing them later changes nothing.
  [[maybe_unused]] detail::PendingChunks<V, ChunkFragmentShader<FragmentShader, N>> pending;

  // Coarse depth culling (depth_bounds.hpp). Triangles whose box in the tile is smaller than two
  // blocks test their few chunks faster than they could ask about blocks (a block's bound is
  // recomputed after each triangle that wrote there, some 170 instructions). Measured with
  // callgrind on `facet bench triangles`: culling from two blocks up costs 10-pixel triangles
  // nothing and 50-pixel ones 5% against culling all; from eight blocks up, 25%. Small triangles
  // are not culled: their chunks cost less than asking.
  constexpr bool kCull = kFunc == CompareFunc::kLess || kFunc == CompareFunc::kLessEqual;
  constexpr int kCullArea = 2 * DepthBounds::kBlock * DepthBounds::kBlock;
  const bool cull =
      kCull && bounds != nullptr && !small && (r.x1 - r.x0) * (r.y1 - r.y0) >= kCullArea;
  const TriangleDepthFloor<N> depth_floor =
      cull ? TriangleDepthFloor<N>(t, planes.d24) : TriangleDepthFloor<N>();
  // The blocks written: each one as it is, where culling asks; else the whole box's.
  if (bounds != nullptr && write_depth && !cull) bounds->wrote(r);
  // Blocks asked about, and those found to hold nothing that can pass (by DepthBounds::block).
  std::uint64_t asked = 0, culled = 0;
  const auto culls_block = [&](int block) {
    const std::uint64_t bit = std::uint64_t{1} << block;
    if ((asked & bit) == 0) {
      asked |= bit;
      const float held_max = bounds->bound(block, depth, planes.width);
      if (depth_floor.template culls<kFunc>(bounds->block_x(block), bounds->block_y(block),
                                            held_max))
        culled |= bit;
    }
    return (culled & bit) != 0;
  };
  // Whether every block of the 8-row band from row y on rules the triangle out.
  const auto culls_band = [&](int y) {
    constexpr int kBlock = DepthBounds::kBlock;
    for (int x = r.x0 - r.x0 % kBlock; x < r.x1; x += kBlock) {
      if (!culls_block(bounds->block(x, y))) return false;
    }
    return true;
  };
  {
    // Each edge at column cx_first's pixel centres, row by row.
    std::int64_t e_first[3]{}, row_step[3]{};
    // Each edge's step to the quad's other row, from an even row (down) and from an odd one (up).
    double other_steps[2][3]{};
    std::int32_t other_steps32[2][3]{};
    {
      const std::int64_t px = cx_first * kSubpixel + half, py = r.y0 * kSubpixel + half;
      for (int k = 0; k < 3; ++k) {
        e_first[k] = t.a[k] * px + t.b[k] * py + t.c[k];
        row_step[k] = t.b[k] * kSubpixel;
        for (int parity = 0; quads && parity < 2; ++parity) {
          const std::int64_t step = parity == 0 ? row_step[k] : -row_step[k];
          other_steps[parity][k] = static_cast<double>(step);
          other_steps32[parity][k] = narrow ? static_cast<std::int32_t>(step) : 0;
        }
      }
    }
    // The small path's edges on row y's first chunk (column cx_first), and their step down.
    Edges32 small_e{}, small_down{};
    if (small) {
      small_e =
          steps32 + Edges32::of([&](int k) { return I{} + static_cast<std::int32_t>(e_first[k]); });
      small_down = Edges32::of([&](int k) { return I{} + static_cast<std::int32_t>(row_step[k]); });
    }
    // The box's columns in each of a small triangle's chunks (at most three: its box is at most
    // 2·kW wide from column r.x0 ≥ cx_first).
    I small_columns[3]{};
    for (int c = 0; small && c < 3; ++c) {
      const I x = cx_first + c * kW + lane_i;
      small_columns[c] = (x >= r.x0) & (x < r.x1);
    }
    for (int y = r.y0; y < r.y1; ++y) {
      // The row's covered pixels lie in [lo, hi), its chunks from column cx0; on the 32-bit
      // path E holds the edges at the chunk's lanes, else e_row at its first pixel.
      int lo = r.x0, hi = r.x1, cx0 = cx_first;
      Edges32 E = small_e;
      double e_row[3]{};
      if (small) {
        small_e = small_e + small_down;
      } else {
        if constexpr (kCull) {
          constexpr int kBlock = DepthBounds::kBlock;
          if (cull && (y == r.y0 || y % kBlock == 0) && culls_band(y)) {
            const int band_end = std::min(r.y1, y - y % kBlock + kBlock);
            for (int k = 0; k < 3; ++k) e_first[k] += row_step[k] * (band_end - y);
            y = band_end - 1;
            continue;
          }
        }
        // Bounded by where each edge crosses zero, estimated in doubles and widened by two
        // pixels each way (the lanes' exact tests decide).
        for (int k = 0; k < 3 && wide; ++k) {
          if (t.a[k] == 0) {
            if (e_first[k] + t.bias[k] < 0) hi = lo;
            continue;
          }
          const double cross =
              std::clamp(-static_cast<double>(e_first[k]) * inv_step[k], -1e9, 1e9);
          const int at = cx_first + static_cast<int>(cross);  // within 1 of the floor
          if (t.a[k] > 0)
            lo = std::max(lo, at - 2);
          else
            hi = std::min(hi, at + 2);
        }
        std::int64_t e_start[3]{};
        for (int k = 0; k < 3; ++k) {
          e_start[k] = e_first[k];
          e_first[k] += row_step[k];
        }
        if (lo >= hi) continue;
        cx0 = lo - lo % kW;
        for (int k = 0; k < 3; ++k) e_start[k] += t.a[k] * kSubpixel * (cx0 - cx_first);
        if (narrow) {
          E = steps32 +
              Edges32::of([&](int k) { return I{} + static_cast<std::int32_t>(e_start[k]); });
        } else {
          for (int k = 0; k < 3; ++k) e_row[k] = static_cast<double>(e_start[k]);
        }
      }
      // The quad's other row: y + 1 from an even row, y − 1 from an odd one.
      const bool even = (y & 1) == 0;
      const double* other_step = other_steps[even ? 0 : 1];
      const std::int32_t* other32 = other_steps32[even ? 0 : 1];
      const std::size_t row = static_cast<std::size_t>(y) * planes.width;
      // (chunk counts the chunks of a small triangle's row, which no culling skips.)
      for (int cx = cx0, chunk = 0; cx < hi; cx += kW, ++chunk) {
        if constexpr (kCull) {
          // A ruled-out block: on to the next one.
          if (cull && culls_block(bounds->block(cx, y))) {
            const int chunks = (DepthBounds::kBlock - cx % DepthBounds::kBlock) / kW;
            if (narrow)
              E = E + chunk_step32 * chunks;
            else
              for (int k = 0; k < 3; ++k) e_row[k] += chunk_step[k] * chunks;
            cx += (chunks - 1) * kW;
            continue;
          }
        }
        const I x = cx + lane_i;
        V e1{}, e2{}, o1{}, o2{};  // o: edges 1 and 2 on the quad's other row
        I cover{};
        if (narrow) {
          cover = E.above(above32);
          e1 = simd::detail::to_float(E.e1);
          e2 = simd::detail::to_float(E.e2);
          if (quads) {
            o1 = simd::detail::to_float(E.e1 + other32[1]);
            o2 = simd::detail::to_float(E.e2 + other32[2]);
          }
          E = E + chunk_step32;
        } else {
          const V e0 = detail::edge_lanes<V>(e_row[0], steps_lo[0], steps_hi[0]);
          e1 = detail::edge_lanes<V>(e_row[1], steps_lo[1], steps_hi[1]);
          e2 = detail::edge_lanes<V>(e_row[2], steps_lo[2], steps_hi[2]);
          if (quads) {
            o1 = detail::edge_lanes<V>(e_row[1] + other_step[1], steps_lo[1], steps_hi[1]);
            o2 = detail::edge_lanes<V>(e_row[2] + other_step[2], steps_lo[2], steps_hi[2]);
          }
          for (int k = 0; k < 3; ++k) e_row[k] += chunk_step[k];
          cover = (e0 >= threshold[0]) & (e1 >= threshold[1]) & (e2 >= threshold[2]);
        }
        cover &= small ? small_columns[chunk] : (x >= lo) & (x < hi);
        if (simd::lane_bits(cover) == 0) continue;
        const V l1 = e1 * t.inv_area;
        const V l2 = e2 * t.inv_area;
        const V z = t.z.f0 + l1 * t.z.d1 + l2 * t.z.d2 + t.depth_offset;
        const V stored = planes.d24 ? store_depth24(z) : z;
        const std::size_t pixel = row + static_cast<std::size_t>(cx);
        const bool full = cx >= owned.x0 && cx + kW <= owned.x1;
        V held{};
        if constexpr (kFunc != CompareFunc::kAlways) {
          if (full) {
            held = detail::load_lanes<V>(depth + pixel);
          } else {
            for (int i = 0; i < kW; ++i) {
              if (cover[i]) held[i] = depth[pixel + static_cast<std::size_t>(i)];
            }
          }
        }
        const I pass = cover & detail::compare_lanes<kFunc>(stored, held, any_compare);
        unsigned bits = simd::lane_bits(pass);
        if (bits == 0) continue;
        if (cull && write_depth) bounds->wrote(bounds->block(cx, y));

        if constexpr (ChunkFragmentShader<FragmentShader, N>) {
          if (!quads) {
            if (pending.add({l1, l2, z, cx, y, bits}, {pass, stored, held, pixel, bits, full}))
              pending.shade(t, shader, writes);
            continue;
          }
        }
        if constexpr (kLaneShader) {
          {
            detail::fragment_lanes(t, bits, x, y, z, l1, l2, f);
            if (quads) {
              // interpolate's derivatives: the varyings on the quad's rows (the fragment's own
              // row, and on the other only those the shader takes derivatives of), differenced
              // across the quad's columns (on its even row) and rows.
              constexpr unsigned kD = lane_derivatives<FragmentShader, N>();
              const V m1 = o1 * t.inv_area, m2 = o2 * t.inv_area;
              std::array<V, N> o;
              detail::varyings_lanes<N, V, kD>(t, m1, m2, o);
              const std::array<V, N>& a = even ? f.varyings : o;
              const std::array<V, N>& b = even ? o : f.varyings;
#pragma GCC unroll 32
              for (std::size_t u = 0; u < static_cast<std::size_t>(N); ++u) {
                if (((kD >> u) & 1) == 0) continue;
                const V left = detail::quad_column<false>(a[u]);
                f.ddx[u] = detail::quad_column<true>(a[u]) - left;
                f.ddy[u] = detail::quad_column<false>(b[u]) - left;
              }
            }
            ColorLanes<V> c{};
            shader.shade_lanes(f, c);
            writes.write(c, {pass, stored, held, pixel, bits, full});
          }
          continue;
        }
        for (; bits != 0; bits &= bits - 1) {
          const int i = __builtin_ctz(bits);
          const std::size_t p = pixel + static_cast<std::size_t>(i);
          if constexpr (kBatchShader) {
            batches.candidates[static_cast<std::size_t>(batches.pending)] = {
                cx + i, y, l1[i], l2[i], z[i], stored[i], p};
            if (++batches.pending == kFragmentBatch) flush();
          } else {
            interpolate(t, cx + i, y, l1[i], l2[i], z[i], frag);
            FragmentOutput<FragmentShader, N> out;
            reset_output(out);
            if (!shader(frag, out)) continue;
            if (write_depth) depth[p] = stored[i];
            base.at(p).write(0, state, out);
          }
        }
      }
    }
  }
  if constexpr (kBatchShader) {
    if (batches.pending > 0) flush();
  }
  if constexpr (ChunkFragmentShader<FragmentShader, N>) pending.shade(t, shader, writes);
}

// The lanes for the state's depth function: LESS, LEQUAL and ALWAYS (or no depth test) each
// compiled on its own, the others through kAnyCompare (with_compare's switch, without its
// lambda: everything here is inlined into the entry points below).
template <typename V, int N, typename FragmentShader, bool kSingle>
FACET_LANE_INLINE void rasterize_triangle_lanes(const TriangleSetup<N>& t, const PixelRect& r,
                                                const PixelRect& owned, const RenderState& state,
                                                const FramebufferPlanes& planes,
                                                FragmentShader& shader, DepthBounds* bounds) {
  using C = CompareFunc;
  switch (state.depth_test ? state.depth_func : C::kAlways) {
    case C::kNever:
      return;
    case C::kLess:
      return rasterize_triangle_lanes<V, C::kLess, N, FragmentShader, kSingle>(
          t, r, owned, state, planes, shader, bounds);
    case C::kLessEqual:
      return rasterize_triangle_lanes<V, C::kLessEqual, N, FragmentShader, kSingle>(
          t, r, owned, state, planes, shader, bounds);
    case C::kAlways:
      return rasterize_triangle_lanes<V, C::kAlways, N, FragmentShader, kSingle>(
          t, r, owned, state, planes, shader, bounds);
    case C::kEqual:
    case C::kGreater:
    case C::kNotEqual:
    case C::kGreaterEqual:
      break;
  }
  rasterize_triangle_lanes<V, detail::kAnyCompare, N, FragmentShader, kSingle>(
      t, r, owned, state, planes, shader, bounds);
}

// The same compiled for four lanes (SSE), and for eight as AVX2 (run only where simd::avx2())
// and as AVX-512 (only where simd::avx512()), each for single RGBA8 targets and for any others.
// A class per form, so that a shader's forms can each be compiled once, in a translation unit of
// their own, instead of in every file that draws with the shader (FACET_EXTERN_FRAGMENT_STAGE,
// fragment_stage.hpp). The members are defined outside the classes: an inline member would still
// be compiled wherever it is used.
template <int N, typename FragmentShader>
struct LanesSse {
  static void draw(const TriangleSetup<N>& t, const PixelRect& r, const PixelRect& owned,
                   const RenderState& state, const FramebufferPlanes& planes,
                   FragmentShader& shader, DepthBounds* bounds);
};
template <int N, typename FragmentShader>
struct LanesAvx2 {
  FACET_TARGET_AVX2 static void draw(const TriangleSetup<N>& t, const PixelRect& r,
                                     const PixelRect& owned, const RenderState& state,
                                     const FramebufferPlanes& planes, FragmentShader& shader,
                                     DepthBounds* bounds);
};
template <int N, typename FragmentShader>
struct LanesAvx512 {
  FACET_TARGET_AVX512 static void draw(const TriangleSetup<N>& t, const PixelRect& r,
                                       const PixelRect& owned, const RenderState& state,
                                       const FramebufferPlanes& planes, FragmentShader& shader,
                                       DepthBounds* bounds);
};

// (Each chooses the target type with an if rather than with_targets: a lambda would not carry
// the function's instruction set, and the lanes inlined into it need that.)
template <int N, typename FragmentShader>
void LanesSse<N, FragmentShader>::draw(const TriangleSetup<N>& t, const PixelRect& r,
                                       const PixelRect& owned, const RenderState& state,
                                       const FramebufferPlanes& planes, FragmentShader& shader,
                                       DepthBounds* bounds) {
  if (planes.single_rgba8)
    rasterize_triangle_lanes<simd::F4, N, FragmentShader, true>(t, r, owned, state, planes, shader,
                                                                bounds);
  else
    rasterize_triangle_lanes<simd::F4, N, FragmentShader, false>(t, r, owned, state, planes, shader,
                                                                 bounds);
}
template <int N, typename FragmentShader>
FACET_TARGET_AVX2 void LanesAvx2<N, FragmentShader>::draw(
    const TriangleSetup<N>& t, const PixelRect& r, const PixelRect& owned, const RenderState& state,
    const FramebufferPlanes& planes, FragmentShader& shader, DepthBounds* bounds) {
  if (planes.single_rgba8)
    rasterize_triangle_lanes<simd::F8, N, FragmentShader, true>(t, r, owned, state, planes, shader,
                                                                bounds);
  else
    rasterize_triangle_lanes<simd::F8, N, FragmentShader, false>(t, r, owned, state, planes, shader,
                                                                 bounds);
}
template <int N, typename FragmentShader>
FACET_TARGET_AVX512 void LanesAvx512<N, FragmentShader>::draw(
    const TriangleSetup<N>& t, const PixelRect& r, const PixelRect& owned, const RenderState& state,
    const FramebufferPlanes& planes, FragmentShader& shader, DepthBounds* bounds) {
  if (planes.single_rgba8)
    rasterize_triangle_lanes<simd::F8, N, FragmentShader, true>(t, r, owned, state, planes, shader,
                                                                bounds);
  else
    rasterize_triangle_lanes<simd::F8, N, FragmentShader, false>(t, r, owned, state, planes, shader,
                                                                 bounds);
}

}  // namespace facet::pipeline
