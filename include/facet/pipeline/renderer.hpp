// Renderer — runs draw calls through the pipeline:
//
//   vertex shading (in parallel batches) → primitive assembly → clipping in homogeneous space
//   (near, far and w always; the sides only beyond a guard band) → perspective division and
//   viewport → culling and polygon mode → setup of triangles, lines or points → binning into
//   64×64 tiles → per-tile rasterization and fragment operations on the worker threads.
//
// Each tile draws its triangles in submission order and tiles do not overlap, so the image is
// the same for any number of threads. The reference path skips the tiles and the threads: it
// rasterizes every triangle over its whole bounding box on the calling thread, the oracle that
// tests hold the tiled path to.
//
// The shaders reach the renderer bound to stages (vertex_stage.hpp, fragment_stage.hpp), which
// it calls per batch of vertices and per tile: the renderer is compiled once per varying count,
// the loops that inline the shaders once per shader type.
#pragma once

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "facet/clip/homogeneous_clip.hpp"
#include "facet/core/error.hpp"
#include "facet/core/thread_pool.hpp"
#include "facet/pipeline/cache_lines.hpp"
#include "facet/pipeline/fragment_stage.hpp"
#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/line_raster.hpp"
#include "facet/pipeline/primitive_assembly.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/shader.hpp"
#include "facet/pipeline/tile_bins.hpp"
#include "facet/pipeline/triangle_raster.hpp"
#include "facet/pipeline/triangle_setup.hpp"
#include "facet/pipeline/vertex_input.hpp"
#include "facet/pipeline/vertex_stage.hpp"

namespace facet::pipeline {

// What a clear writes; unset members are left alone (glClear's mask).
struct ClearValues {
  std::optional<glm::vec4> color;
  std::optional<float> depth;
  std::optional<std::uint8_t> stencil;
  int attachment = -1;  // the colour attachment cleared (glClearBuffer), −1: every one
};

// A draw of typed vertices: the vertex shader takes a `const Vertex&`.
template <typename Vertex>
struct DrawCall {
  std::span<const Vertex> vertices;
  std::span<const std::uint32_t> indices;  // empty: the vertices in order
  Primitive primitive = Primitive::kTriangles;
  std::optional<std::uint32_t> restart_index;
  int instances = 1;
  // GL's edge flags, one per vertex (empty: all set): in line and point polygon modes an edge of
  // independent triangles, quads or polygons is drawn only when the vertex starting it is
  // flagged.
  std::span<const std::uint8_t> edge_flags;
};

// A draw from vertex buffers through attribute descriptions (vertex_input.hpp): the vertex
// shader takes a `const VertexInput<K>&`.
struct BufferDrawCall {
  std::span<const VertexBuffer* const> buffers;
  std::span<const VertexAttribute> attributes;
  std::size_t vertex_count = 0;
  std::span<const std::byte> indices;  // empty: vertices 0 to vertex_count − 1 in order
  IndexType index_type = IndexType::kUint32;
  Primitive primitive = Primitive::kTriangles;
  std::optional<std::uint32_t> restart_index;
  int instances = 1;
  std::span<const std::uint8_t> edge_flags;  // as DrawCall's
};

namespace detail {

template <typename T>
struct ShadedVertexSize;
template <int N>
struct ShadedVertexSize<ShadedVertex<N>> {
  static constexpr int value = N;
};

template <typename VS, typename Vertex>
using ShadedOf =
    std::remove_cvref_t<decltype(shade(std::declval<VS&>(), std::declval<const Vertex&>(), 0))>;

template <typename VS, typename Vertex>
using LayoutOf = VaryingLayout<ShadedVertexSize<ShadedOf<VS, Vertex>>::value>;

// Where a draw's vertices come from: a typed array, or buffers through attributes.
template <typename Vertex>
struct ArraySource {
  using Value = Vertex;
  std::span<const Vertex> vertices;
  const Vertex& operator()(std::size_t i, int) const noexcept { return vertices[i]; }
};

template <int K>
struct BufferSource {
  using Value = VertexInput<K>;
  std::span<const VertexAttribute> attributes;
  std::span<const VertexBuffer* const> buffers;
  VertexInput<K> operator()(std::size_t i, int instance) const noexcept {
    return fetch_vertex<K>(attributes, buffers, i, instance);
  }
};

}  // namespace detail

// How far beyond the viewport, in pixels, triangles are left unclipped at the sides.
inline constexpr double kGuardBand = 8192;
// The most vertices clipping leaves of a triangle: one more per plane of the view volume, the
// w plane and eight user planes.
inline constexpr std::size_t kClipCapacity = 3 + 7 + clip::UserPlanes::kMax;
// The largest viewport size and origin, in pixels: larger ones are clamped, as GL clamps to its
// implementation's GL_MAX_VIEWPORT_DIMS and GL_VIEWPORT_BOUNDS_RANGE. With the guard band, every
// vertex then lies inside the coordinates triangle setup represents.
inline constexpr int kMaxViewport = 1 << 19;
static_assert(2.0 * kMaxViewport + kGuardBand < kMaxWindowCoordinate);

// The viewport with its origin and size clamped to kMaxViewport.
inline Viewport clamped_viewport(Viewport vp) noexcept {
  vp.x = std::clamp(vp.x, -kMaxViewport, kMaxViewport);
  vp.y = std::clamp(vp.y, -kMaxViewport, kMaxViewport);
  vp.width = std::min(vp.width, kMaxViewport);
  vp.height = std::min(vp.height, kMaxViewport);
  return vp;
}
// The bytes of primitive setups binned before the tiles are drawn and the bins emptied. Each
// flush is a pass over the cache lines of every tile its primitives touch, so few large flushes
// draw faster than many small ones (measured on `facet bench triangles`, 100,000 triangles of
// 10 pixels: a flush every 16,384 triangles took 35-75% longer than every 65,536, and one
// flush for all some 10% less); this bounds the memory they hold instead.
inline constexpr std::size_t kMaxBinnedBytes = std::size_t{32} << 20;
// How many setups of that type kMaxBinnedBytes holds.
template <typename Setup>
inline constexpr std::size_t kMaxBinned = kMaxBinnedBytes / sizeof(Setup);

namespace detail {

// Reads the cache lines of a single-sampled framebuffer's depths and RGBA8 colours inside
// `rect`, ahead of drawing there: the tile's lines arrive together, their loads overlapping,
// instead of each first touch stalling the rasterizer in turn. (Prefetch instructions for the
// whole tile did not do it: issued 512 at once, most are dropped. With them, 10,000 triangles of
// 10 pixels at 1080p took 1.9 times as long; 100,000 took 15% longer.)
inline void prefetch_pixels(const FramebufferPlanes& planes, const PixelRect& rect) noexcept {
  if (planes.samples != 1 || rect.empty()) return;
  const auto width = static_cast<std::size_t>(rect.x1 - rect.x0);
  for (int y = rect.y0; y < rect.y1; ++y) {
    const std::size_t first = static_cast<std::size_t>(y) * static_cast<std::size_t>(planes.width) +
                              static_cast<std::size_t>(rect.x0);
    if (planes.depth[0] != nullptr) touch_bytes(planes.depth[0] + first, width * sizeof(float));
    if (planes.single_rgba8)
      touch_bytes(static_cast<const Rgba8*>(planes.color[0][0]) + first, width * sizeof(Rgba8));
  }
}

// One worker's part of a parallel setup: its triangles' setups and their bins, on cache lines of
// their own. (Side by side in arrays of their own, the parts' vectors shared the cache line that
// holds their ends, which each worker writes at every triangle, whenever the allocation put
// them in one line: 100,000 triangles of 10 pixels then took 2.3 times as long to set up on two
// threads, 7.8 ms instead of 3.4, in one process out of two or three.)
template <int N>
struct alignas(64) SetupPart {
  std::vector<TriangleSetup<N>> setups;
  TileBins bins;
};

}  // namespace detail

class Renderer {
 public:
  // `threads` workers for vertex batches and tiles (−1: the hardware's threads; 0: everything on
  // the calling thread).
  explicit Renderer(int threads = -1);

  RenderState& state() noexcept { return state_; }
  const RenderState& state() const noexcept { return state_; }
  // The scalar, untiled, single-threaded reference rasterizer instead of the tiled one.
  void set_reference(bool on) noexcept { reference_ = on; }
  int threads() const noexcept { return pool_.thread_count(); }

  // Clears as glClear does: inside the scissor rectangle, through the colour mask, the depth
  // write mask and the front stencil write mask; rows in parallel on the workers.
  void clear(Framebuffer& fb, const ClearValues& values);

  // Throws kInvalidArgument for an index past the vertex array (before drawing anything) or a
  // negative instance count.
  template <typename Vertex, typename VS, typename FS>
  void draw(Framebuffer& fb, const DrawCall<Vertex>& call, VS&& vertex_shader, FS&& fragment_shader,
            const detail::LayoutOf<VS, Vertex>& layout = {}) {
    const detail::ArraySource<Vertex> source{call.vertices};
    draw_with<std::decay_t<VS>, std::decay_t<FS>>(
        fb, source, call.vertices.size(), call.indices, call.primitive, call.restart_index,
        call.instances, vertex_shader, fragment_shader, layout, call.edge_flags);
  }
  // The same from buffers, with K attribute locations. Also throws kInvalidArgument for
  // attributes that are malformed or read past their buffers, before drawing anything.
  template <int K, typename VS, typename FS>
  void draw(Framebuffer& fb, const BufferDrawCall& call, VS&& vertex_shader, FS&& fragment_shader,
            const detail::LayoutOf<VS, VertexInput<K>>& layout = {}) {
    check_vertex_input(call.attributes, call.buffers, K, call.vertex_count, call.instances);
    std::span<const std::uint32_t> indices;
    if (!call.indices.empty()) {
      widen_indices(call.indices, call.index_type, widened_);
      indices = widened_;
    }
    const detail::BufferSource<K> source{call.attributes, call.buffers};
    draw_with<std::decay_t<VS>, std::decay_t<FS>>(
        fb, source, call.vertex_count, indices, call.primitive, call.restart_index, call.instances,
        vertex_shader, fragment_shader, layout, call.edge_flags);
  }

  // A draw with its shaders bound to stages (vertex_stage.hpp, fragment_stage.hpp): what every
  // draw comes to, compiled once per varying count N, and the way to draw with shaders chosen
  // at run time. `vertices` shades vertices [0, vertex_count); `indices` (empty: the vertices
  // in order) assemble the primitives, with `edge_flags` as DrawCall's. Throws as draw does.
  template <int N>
  void draw_stages(Framebuffer& fb, const VertexStage<N>& vertices, std::size_t vertex_count,
                   std::span<const std::uint32_t> indices, Primitive primitive,
                   std::optional<std::uint32_t> restart_index, int instances,
                   const FragmentStage<N>& fragments, const VaryingLayout<N>& layout,
                   std::span<const std::uint8_t> edge_flags = {});

 private:
  // Binds copies of the shaders, made once per draw, to their stages.
  template <typename VS, typename FS, typename Source>
  void draw_with(Framebuffer& fb, const Source& source, std::size_t vertex_count,
                 std::span<const std::uint32_t> indices, Primitive primitive,
                 std::optional<std::uint32_t> restart_index, int instances, const VS& vertex_shader,
                 const FS& fragment_shader,
                 const detail::LayoutOf<VS, typename Source::Value>& layout,
                 std::span<const std::uint8_t> edge_flags) {
    constexpr int N = detail::ShadedVertexSize<detail::ShadedOf<VS, typename Source::Value>>::value;
    const VS vs(vertex_shader);
    const FS fs(fragment_shader);
    draw_stages<N>(fb, VertexStage<N>::of(source, vs), vertex_count, indices, primitive,
                   restart_index, instances, FragmentStage<N>::of(fs), layout, edge_flags);
  }
  PixelRect target_rect(const Framebuffer& fb) const noexcept;

  ThreadPool pool_;
  RenderState state_;
  bool reference_ = false;
  TileBins bins_;
  std::vector<std::uint32_t> tiles_;
  std::vector<AssembledTriangle> triangles_;
  std::vector<AssembledLine> lines_;
  std::vector<std::uint32_t> sequential_;
  std::vector<std::uint32_t> widened_;
  std::vector<std::uint32_t> order_;  // the reference path's: every setup, in submission order
};

template <int N>
void Renderer::draw_stages(Framebuffer& fb, const VertexStage<N>& vertices,
                           std::size_t vertex_count, std::span<const std::uint32_t> indices,
                           Primitive primitive, std::optional<std::uint32_t> restart_index,
                           int instances, const FragmentStage<N>& fragments,
                           const VaryingLayout<N>& layout,
                           std::span<const std::uint8_t> edge_flags) {
  using Shaded = ShadedVertex<N>;
  if (instances < 0) throw_invalid_argument("instances", instances, "must be ≥ 0");
  // Filled triangles are set up and binned on the workers, in parallel where there are several.
  // (With one, too: there it sets up on the core that shaded the vertices and draws the tiles,
  // not on the calling thread's, which made 1-thread frames of 100,000 triangles 3-4% faster at
  // 10 pixels and 1.5% at 50.)
  const bool setup_on_workers = !reference_ && pool_.thread_count() > 0 &&
                                state_.polygon_mode == PolygonMode::kFill &&
                                !is_line_primitive(primitive) && !is_point_primitive(primitive);
  // Of those, a list of triangles without indices (none of whose vertices is the restart index):
  // each worker shades the vertices of its own triangles in small batches and sets them up at
  // once (below), without the index stream, the assembled triangles or the array of shaded
  // vertices.
  const bool listed = setup_on_workers && indices.empty() && primitive == Primitive::kTriangles &&
                      !(restart_index && *restart_index < vertex_count);
  if (indices.empty() && !listed) {
    sequential_.resize(vertex_count);
    std::iota(sequential_.begin(), sequential_.end(), 0u);
    indices = sequential_;
  }
  for (std::uint32_t i : indices) {
    if (i >= vertex_count && !(restart_index && i == *restart_index))
      throw_invalid_argument("vertex index", i, str_cat("is past the ", vertex_count, " vertices"));
  }
  triangles_.clear();
  lines_.clear();
  const bool any_flat = std::ranges::find(layout.modes, Interpolation::kFlat) != layout.modes.end();
  const QuadDiagonal diagonal = any_flat ? QuadDiagonal::kThroughLast : QuadDiagonal::kThroughFirst;
  const std::size_t listed_triangles = listed ? vertex_count / 3 : 0;
  if (listed) {
    // Every triangle of the list is assembled as its first one is, vertices 0, 1 and 2.
    if (listed_triangles == 0) return;
    constexpr std::uint32_t kFirst[3] = {0, 1, 2};
    assemble_triangles(primitive, kFirst, restart_index, state_.provoking_vertex, diagonal,
                       triangles_);
  } else if (is_line_primitive(primitive)) {
    assemble_lines(primitive, indices, restart_index, state_.provoking_vertex, lines_);
    if (lines_.empty()) return;
  } else if (!is_point_primitive(primitive)) {
    assemble_triangles(primitive, indices, restart_index, state_.provoking_vertex, diagonal,
                       triangles_);
    if (triangles_.empty()) return;
    // Assembly keeps these primitives' vertex order, so edge k of a triangle starts at v[k].
    const bool flagged = primitive == Primitive::kTriangles || primitive == Primitive::kQuads ||
                         primitive == Primitive::kPolygon;
    if (flagged && edge_flags.size() >= vertex_count && state_.polygon_mode != PolygonMode::kFill)
      for (AssembledTriangle& t : triangles_)
        for (int k = 0; k < 3; ++k)
          if (edge_flags[t.v[k]] == 0) t.edges &= static_cast<std::uint8_t>(~(1u << k));
  }
  if (instances == 0 || (indices.empty() && !listed)) return;

  const RenderState& s = state_;
  const Viewport vp = clamped_viewport(
      s.viewport.width > 0 && s.viewport.height > 0
          ? s.viewport
          : Viewport{0, 0, fb.width(), fb.height(), s.viewport.near, s.viewport.far});
  // Nothing is drawn outside the viewport (the guard band only spares clipping work), the
  // scissor rectangle or the framebuffer.
  const PixelRect target =
      target_rect(fb).intersect({vp.x, vp.y, vp.x + vp.width, vp.y + vp.height});
  if (target.empty()) return;
  const double half_w = 0.5 * vp.width, half_h = 0.5 * vp.height;
  const double cx = vp.x + half_w, cy = vp.y + half_h;
  const float z_scale = 0.5f * (vp.far - vp.near), z_mid = 0.5f * (vp.far + vp.near);
  // Clip-space positions scaled so that the side planes lie at the guard band.
  const float gx = static_cast<float>(half_w / (half_w + kGuardBand));
  const float gy = static_cast<float>(half_h / (half_h + kGuardBand));
  auto guard_position = [gx, gy](const Shaded& v) {
    return glm::vec4(v.position.x * gx, v.position.y * gy, v.position.z, v.position.w);
  };
  auto lerp = [](const Shaded& a, const Shaded& b, double t) {
    Shaded r;
    const float f = static_cast<float>(t);
    r.position = a.position + (b.position - a.position) * f;
    for (int i = 0; i < N; ++i) {
      const auto u = static_cast<std::size_t>(i);
      r.varyings[u] = a.varyings[u] + (b.varyings[u] - a.varyings[u]) * f;
    }
    return r;
  };
  auto to_window = [&](const Shaded& v) {
    WindowVertex<N> wv;
    const float inv_w = 1.0f / v.position.w;
    wv.x = cx + half_w * (v.position.x * inv_w);
    wv.y = cy + half_h * (v.position.y * inv_w);
    wv.z = z_mid + z_scale * (v.position.z * inv_w);
    wv.inv_w = inv_w;
    wv.varyings = v.varyings;
    return wv;
  };
  const bool front_ccw = s.front_face == FrontFace::kCounterClockwise;
  auto culled = [&](bool front) {
    switch (s.cull) {
      case CullMode::kNone:
        return false;
      case CullMode::kFront:
        return front;
      case CullMode::kBack:
        return !front;
      case CullMode::kFrontAndBack:
        return true;
    }
    return false;
  };

  // Storage kept from one draw to the next (per thread, per varying count): allocating it anew
  // each draw costs page faults on every frame. (Each thread_local is named through a
  // reference, so that the workers' lambdas see the calling thread's storage, not their own.)
  thread_local std::vector<TriangleSetup<N>> triangle_storage;
  thread_local std::vector<LineSetup<N>> line_storage;
  thread_local std::vector<PointSetup<N>> point_storage;
  std::vector<TriangleSetup<N>>& triangles = triangle_storage;
  std::vector<LineSetup<N>>& lines = line_storage;
  std::vector<PointSetup<N>>& points = point_storage;
  triangles.clear();
  lines.clear();
  points.clear();
  bins_.reset(fb.width(), fb.height());
  // Draws `tiles` (of `grid`) on the workers: draw(tile, rect) for each, with the tile's part
  // of the target, after reading its pixels' cache lines. (The fragment stage gives each call
  // its own copy of the shader, so shaders may keep per-fragment state.) Affine: the same worker
  // draws a tile from one frame to the next, as far as the load allows, and with it the rows the
  // clear gave that worker (renderer.cpp), so the tile's pixels are still in that core's caches.
  // (Handing tiles out in turn made the 2-thread frames of 100,000 triangles a quarter slower at
  // 10 and at 50 pixels: on this machine each core has caches of its own, and a tile's pixels
  // were mostly in the other one's.)
  auto draw_tiles = [&](std::span<const std::uint32_t> tiles, const TileBins& grid, auto&& draw) {
    pool_.run(
        tiles.size(),
        [&](std::size_t task, int) {
          const std::uint32_t tile = tiles[task];
          const PixelRect rect = grid.tile_rect(tile).intersect(target);
          detail::prefetch_pixels(fb.planes(), rect);
          draw(tile, rect);
        },
        Schedule::kAffine);
  };
  // Draws the binned primitives: over the whole target on this thread for the reference path,
  // else tile by tile on the workers. (Lines and points are flushed apart from triangles.)
  auto flush_setups = [&](auto& setups) {
    if (setups.empty()) return;
    if (reference_) {
      order_.resize(setups.size());
      std::iota(order_.begin(), order_.end(), 0u);
      fragments.draw(setups, order_, target, s, fb, true);
    } else {
      for (std::size_t i = 0; i < setups.size(); ++i)
        bins_.add(static_cast<std::uint32_t>(i), setups[i].bounds);
      draw_tiles(bins_.occupied(), bins_, [&](std::uint32_t tile, const PixelRect& rect) {
        fragments.draw(setups, bins_.triangles(tile), rect, s, fb, false);
      });
      bins_.clear();
    }
    setups.clear();
  };
  auto flush = [&] {
    flush_setups(triangles);
    flush_setups(lines);
    flush_setups(points);
  };
  auto push = [&](auto& setups, const auto& setup) {
    setups.push_back(setup);
    if (setups.size() >= kMaxBinned<std::remove_cvref_t<decltype(setup)>>) flush();
  };
  // Polygon offset for a primitive of the given polygon mode, from its depth slopes.
  auto offset_for = [&](bool enabled, const TriangleSetup<N>& t) {
    if (!enabled) return 0.0f;
    const glm::vec2 slopes = depth_slopes(t);
    return s.polygon_offset.factor * std::max(std::abs(slopes.x), std::abs(slopes.y)) +
           s.polygon_offset.units * 0x1p-24f;
  };
  const bool multisampled = fb.samples() > 1 && s.multisample;
  const bool region_lines = multisampled || s.line_smooth;
  // (A point sprite is a square, never smoothed: GL 2.0 §3.3.)
  const bool smooth_points = s.point_smooth && !s.point_sprite;
  const bool region_points = multisampled || smooth_points;
  auto add_segment = [&](const WindowVertex<N>& a, const WindowVertex<N>& b, int provoking,
                         bool front, float offset) {
    LineSetup<N> l;
    if (!setup_line(a, b, provoking, layout, s.line_width, region_lines, target, l)) return;
    l.front_facing = front;
    l.depth_offset = offset;
    push(lines, l);
  };
  // With the line stipple on, a line is drawn as its stipple's runs of set bits, as Mesa's draw
  // module splits stippled lines: of a line of length L = max(|dx|, |dy|) in window space, step
  // i (0 ≤ i < L) tests bit ⌊(c + i) / factor⌋ mod 16, c the counter, and each run of set bits
  // is the segment between fractions start / L and end / L of the line, everything
  // interpolated linearly in window space; then c grows by the ⌈L⌉ steps. The counter
  // restarts with each primitive (`starts`) and runs on along a strip or loop.
  int stipple_counter = 0;
  auto add_line = [&](const WindowVertex<N>& a, const WindowVertex<N>& b, int provoking, bool front,
                      float offset, bool starts = true) {
    const LineStipple& st = s.line_stipple;
    if (!st.enabled) return add_segment(a, b, provoking, front, offset);
    if (starts) stipple_counter = 0;
    const double length = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    const auto at = [&](double t) {
      WindowVertex<N> v;
      const auto f = static_cast<float>(t);
      v.x = a.x + (b.x - a.x) * t;
      v.y = a.y + (b.y - a.y) * t;
      v.z = a.z + (b.z - a.z) * f;
      v.inv_w = a.inv_w + (b.inv_w - a.inv_w) * f;
      for (std::size_t k = 0; k < static_cast<std::size_t>(N); ++k)
        v.varyings[k] = a.varyings[k] + (b.varyings[k] - a.varyings[k]) * f;
      return v;
    };
    const int base = stipple_counter;
    const auto on = [&](int i) {
      return ((st.pattern >> (((base + i) / std::max(st.factor, 1)) & 15)) & 1) != 0;
    };
    bool state = false;
    double start = 0;
    int i = 0;
    for (; i < length; ++i) {
      const bool bit = on(i);
      if (bit == state) continue;
      if (state && start != i)
        add_segment(at(start / length), at(i / length), provoking, front, offset);
      if (!state) start = i;
      state = bit;
    }
    if (state && start < length) add_segment(at(start / length), b, provoking, front, offset);
    stipple_counter += i;
  };
  auto add_point = [&](const WindowVertex<N>& p, bool front, float offset) {
    PointSetup<N> setup;
    const float size = s.point_size_varying >= 0 && s.point_size_varying < N
                           ? p.varyings[static_cast<std::size_t>(s.point_size_varying)]
                           : s.point_size;
    if (!setup_point(p, size, region_points, smooth_points, target, setup, s.point_sprite)) return;
    setup.front_facing = front;
    setup.depth_offset = offset;
    push(points, setup);
  };
  // The triangles of a filled convex polygon, set up as a fan and passed to out(setup).
  auto fill_polygon = [&](const WindowVertex<N>* w, int n, int provoking, auto&& out) {
    // The fan's triangles of a convex polygon all face the same way.
    for (int k = 1; k + 1 < n; ++k) {
      TriangleSetup<N> t;
      if (!setup_triangle(w[0], w[k], w[k + 1], n == 3 ? provoking : 0, layout, front_ccw, target,
                          t, s.ties)) {
        continue;
      }
      if (culled(t.front_facing)) return;
      t.depth_offset = offset_for(s.polygon_offset.fill, t);
      out(t);
    }
  };
  // A convex polygon in window space (a triangle, or what clipping left of one): filled as a
  // fan, or in line or point mode as its flagged edges or the vertices that start them, facing
  // as its first triangle.
  auto add_polygon = [&](const WindowVertex<N>* w, const bool* edge, int n, int provoking) {
    if (s.polygon_mode == PolygonMode::kFill) {
      fill_polygon(w, n, provoking, [&](const TriangleSetup<N>& t) { push(triangles, t); });
      return;
    }
    TriangleSetup<N> first;
    const PixelRect anywhere{INT_MIN / 2, INT_MIN / 2, INT_MAX / 2, INT_MAX / 2};
    bool have_first = false;
    for (int k = 1; k + 1 < n && !have_first; ++k) {
      have_first =
          setup_triangle(w[0], w[k], w[k + 1], 0, layout, front_ccw, anywhere, first, s.ties);
    }
    if (!have_first || culled(first.front_facing)) return;
    const bool front = first.front_facing;
    if (s.polygon_mode == PolygonMode::kLine) {
      const float offset = offset_for(s.polygon_offset.line, first);
      for (int k = 0; k < n; ++k) {
        if (edge[k]) add_line(w[k], w[(k + 1) % n], 0, front, offset);
      }
    } else {
      const float offset = offset_for(s.polygon_offset.point, first);
      for (int k = 0; k < n; ++k) {
        if (edge[k]) add_point(w[k], front, offset);
      }
    }
  };
  auto finite = [](const glm::vec4& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
  };
  auto outcode = [&](const Shaded& v) -> std::uint8_t {
    const glm::vec4 p = guard_position(v);
    if (!finite(p)) return 0xFF;
    std::uint8_t code = clip::clip_outcode(p);
    if (!(clip::plane_distance(p, 6) >= 0)) code |= 64;  // w below ε
    return code;
  };
  // The user clip planes for guard_position's scaled coordinates.
  clip::UserPlanes user = s.clip_planes;
  for (int i = 0; i < user.count; ++i) {
    user.planes[static_cast<std::size_t>(i)][0] /= static_cast<double>(gx);
    user.planes[static_cast<std::size_t>(i)][1] /= static_cast<double>(gy);
  }
  auto user_code = [&](const Shaded& v) -> std::uint16_t {
    return user.count == 0 ? 0 : user.outcode(v, guard_position(v));
  };
  // Flat varyings travel with every vertex of a primitive that clipping may replace.
  auto with_flat = [&](Shaded v, const Shaded& provoking) {
    for (int i = 0; i < N; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (layout.modes[u] == Interpolation::kFlat) v.varyings[u] = provoking.varyings[u];
    }
    return v;
  };

  thread_local std::vector<Shaded> shaded_storage;
  std::vector<Shaded>& shaded = shaded_storage;
  shaded.resize(listed ? 0 : vertex_count);
  // Clips a triangle of shaded vertices and passes what is left, a convex polygon in window
  // space with its edge flags, to emit(vertices, edges, count, provoking).
  auto clip_triangle = [&](const Shaded* const* v, const AssembledTriangle& tri, auto&& emit) {
    const std::uint8_t codes[3] = {outcode(*v[0]), outcode(*v[1]), outcode(*v[2])};
    if (codes[0] == 0xFF || codes[1] == 0xFF || codes[2] == 0xFF) return;  // not finite
    if (codes[0] & codes[1] & codes[2]) return;                            // all outside one plane
    std::uint16_t users = 0;
    if (user.count > 0) {
      const std::uint16_t u[3] = {user_code(*v[0]), user_code(*v[1]), user_code(*v[2])};
      if (u[0] & u[1] & u[2]) return;
      users = static_cast<std::uint16_t>(u[0] | u[1] | u[2]);
    }
    if ((codes[0] | codes[1] | codes[2]) == 0 && users == 0) {
      // (Initialized from to_window directly: default-constructing them first costs as much.)
      const WindowVertex<N> w[3] = {to_window(*v[0]), to_window(*v[1]), to_window(*v[2])};
      const bool edges[3] = {(tri.edges & 1) != 0, (tri.edges & 2) != 0, (tri.edges & 4) != 0};
      emit(w, edges, 3, tri.provoking);
      return;
    }
    // Crossing a plane: clip in homogeneous space.
    clip::ClipPolygon<Shaded, kClipCapacity> poly, scratch;
    for (int k = 0; k < 3; ++k)
      poly.push(with_flat(*v[k], *v[tri.provoking]), (tri.edges >> k) & 1);
    const int n =
        clip::clip_polygon(poly, scratch, clip::kClipAllPlanes, guard_position, lerp, user);
    WindowVertex<N> w[kClipCapacity];
    for (int k = 0; k < n; ++k) w[k] = to_window(poly.vertices[static_cast<std::size_t>(k)]);
    emit(w, poly.edge.data(), n, 0);
  };
  thread_local std::vector<detail::SetupPart<N>> part_storage;
  std::vector<detail::SetupPart<N>>& parts = part_storage;
  if (setup_on_workers) parts.resize(static_cast<std::size_t>(pool_.thread_count()));

  for (int instance = 0; instance < instances; ++instance) {
    if (!listed) {
      pool_.parallel_for(
          0, shaded.size(), 1024,
          [&](std::size_t lo, std::size_t hi) { vertices.shade(lo, hi, instance, &shaded[lo]); },
          Schedule::kAffine);
    }
    if (is_point_primitive(primitive)) {
      for (std::uint32_t i : indices) {
        if (restart_index && i == *restart_index) continue;
        // A point is drawn when its centre is inside the view volume.
        const glm::vec4 p = shaded[i].position;
        if (!finite(p) || !clip::clip_point_visible(p) || user_code(shaded[i]) != 0) continue;
        add_point(to_window(shaded[i]), true, 0);
      }
      continue;
    }
    if (is_line_primitive(primitive)) {
      for (const AssembledLine& line : lines_) {
        const Shaded& provoking = shaded[line.v[line.provoking]];
        Shaded a = with_flat(shaded[line.v[0]], provoking),
               b = with_flat(shaded[line.v[1]], provoking);
        const std::uint8_t ca = outcode(a), cb = outcode(b);
        if (ca == 0xFF || cb == 0xFF || (ca & cb)) continue;
        const std::uint16_t ua = user_code(a), ub = user_code(b);
        if (ua & ub) continue;
        if (((ca | cb) != 0 || (ua | ub) != 0) &&
            !clip::clip_line(a, b, clip::kClipAllPlanes, guard_position, lerp, user))
          continue;
        add_line(to_window(a), to_window(b), 1, true, 0, line.starts);
      }
      continue;
    }
    if (setup_on_workers) {
      // Setup and binning on every worker, each over its share of the triangles into its own
      // setups and bins; then each tile draws the workers' triangles in worker order, which is
      // submission order.
      flush();
      const std::size_t part_count = parts.size();
      constexpr std::size_t kBatch = kMaxBinned<TriangleSetup<N>>;
      const std::size_t triangle_count = listed ? listed_triangles : triangles_.size();
      for (std::size_t b0 = 0; b0 < triangle_count; b0 += kBatch) {
        const std::size_t count = std::min(kBatch, triangle_count - b0);
        pool_.run(
            part_count,
            // (Affine: worker w sets up part w, whose vertices it shaded when the mesh's
            // triangles come in the order of their vertices.)
            [&](std::size_t part, int) {
              std::vector<TriangleSetup<N>>& out = parts[part].setups;
              TileBins& bins = parts[part].bins;
              out.clear();
              bins.reset(fb.width(), fb.height());
              const std::size_t lo = b0 + count * part / part_count,
                                hi = b0 + count * (part + 1) / part_count;
              auto set_up = [&](const WindowVertex<N>* w, const bool*, int n, int provoking) {
                fill_polygon(w, n, provoking, [&](const TriangleSetup<N>& t) { out.push_back(t); });
              };
              if (listed) {
                // The triangles' vertices shaded kListedBatch triangles at a time, into storage
                // of this worker's own that stays in its cache.
                constexpr std::size_t kListedBatch = 128;
                thread_local std::vector<Shaded> batch_storage;
                std::vector<Shaded>& batch = batch_storage;
                batch.resize(3 * kListedBatch);
                const AssembledTriangle& tri = triangles_[0];
                for (std::size_t i0 = lo; i0 < hi; i0 += kListedBatch) {
                  const std::size_t i1 = std::min(hi, i0 + kListedBatch);
                  vertices.shade(3 * i0, 3 * i1, instance, batch.data());
                  for (std::size_t i = 0; i < i1 - i0; ++i) {
                    const Shaded* first = &batch[3 * i];
                    const Shaded* v[3] = {first + tri.v[0], first + tri.v[1], first + tri.v[2]};
                    clip_triangle(v, tri, set_up);
                  }
                }
              } else {
                for (std::size_t i = lo; i < hi; ++i) {
                  const AssembledTriangle& tri = triangles_[i];
                  const Shaded* v[3] = {&shaded[tri.v[0]], &shaded[tri.v[1]], &shaded[tri.v[2]]};
                  clip_triangle(v, tri, set_up);
                }
              }
              for (std::size_t i = 0; i < out.size(); ++i)
                bins.add(static_cast<std::uint32_t>(i), out[i].bounds);
            },
            Schedule::kAffine);
        tiles_.clear();
        for (std::uint32_t tile = 0; tile < parts[0].bins.tile_count(); ++tile) {
          for (const detail::SetupPart<N>& p : parts) {
            if (!p.bins.triangles(tile).empty()) {
              tiles_.push_back(tile);
              break;
            }
          }
        }
        draw_tiles(tiles_, parts[0].bins, [&](std::uint32_t tile, const PixelRect& rect) {
          for (const detail::SetupPart<N>& p : parts)
            fragments.draw(p.setups, p.bins.triangles(tile), rect, s, fb, false);
        });
      }
      for (detail::SetupPart<N>& p : parts) p.bins.clear();
      continue;
    }
    for (const AssembledTriangle& tri : triangles_) {
      const Shaded* v[3] = {&shaded[tri.v[0]], &shaded[tri.v[1]], &shaded[tri.v[2]]};
      clip_triangle(v, tri, add_polygon);
    }
  }
  flush();
}

}  // namespace facet::pipeline
