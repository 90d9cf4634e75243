// The fragment side of a draw: set-up triangles, lines and points rasterized with one fragment
// shader, inside one tile on a worker or over the whole target for the reference path, with the
// fragment operations after the shader.
//
// A FragmentStage binds a shader to the rasterizers compiled for its type (FragmentKernels),
// which the renderer calls once per tile and kind of primitive; everything per fragment happens
// inside them, with the shader inlined. So the renderer is compiled once per varying count, and
// a shader's rasterizers (the scalar and multisampled ones, and the three SIMD forms of the
// lanes, each for every depth function) once per shader type: in every file that draws with
// the shader, unless its header declares them compiled elsewhere with
// FACET_EXTERN_FRAGMENT_STAGE and four translation units define them, one for the kernels and
// one per SIMD form (src/pipeline/fragment_stages*.cpp for the pipeline's shaders).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

#include "facet/pipeline/cache_lines.hpp"
#include "facet/pipeline/depth_bounds.hpp"
#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/lane_raster.hpp"
#include "facet/pipeline/line_raster.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/triangle_raster.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

// The rasterizers of one fragment shader type FS (a class, a function pointer or a lambda's
// type; neither const nor a reference). Each draws setups[i] for each i of `order`, in that
// order, inside `rect`, with its own copy of the shader `*shader`: the triangles through the
// SIMD lanes and the depth bounds of the tile `rect` lies in, or with `reference` through the
// scalar rasterizer alone.
template <int N, typename FS>
struct FragmentKernels {
  static_assert(std::is_same_v<FS, std::decay_t<FS>>);

  static void triangles(const void* shader, std::span<const TriangleSetup<N>> setups,
                        std::span<const std::uint32_t> order, const PixelRect& rect,
                        const RenderState& state, Framebuffer& fb, bool reference);
  static void lines(const void* shader, std::span<const LineSetup<N>> setups,
                    std::span<const std::uint32_t> order, const PixelRect& rect,
                    const RenderState& state, Framebuffer& fb, bool reference);
  static void points(const void* shader, std::span<const PointSetup<N>> setups,
                     std::span<const std::uint32_t> order, const PixelRect& rect,
                     const RenderState& state, Framebuffer& fb, bool reference);
};

template <int N, typename FS>
void FragmentKernels<N, FS>::triangles(const void* shader, std::span<const TriangleSetup<N>> setups,
                                       std::span<const std::uint32_t> order, const PixelRect& rect,
                                       const RenderState& state, Framebuffer& fb, bool reference) {
  FS fs = *static_cast<const FS*>(shader);
  // The depth bounds are kept from one triangle to the next. The setups of a tile are scattered
  // through the array: fetch a few ahead.
  DepthBounds bounds(rect);
  constexpr std::size_t kAhead = 4;
  for (std::size_t j = 0; j < order.size(); ++j) {
    if (j + kAhead < order.size()) detail::prefetch(&setups[order[j + kAhead]]);
    rasterize_triangle(setups[order[j]], rect, state, fb, fs, reference,
                       reference ? nullptr : &bounds);
  }
  add_counted_samples(state);
}

// Lines and points do not use the depth bounds.
template <int N, typename FS>
void FragmentKernels<N, FS>::lines(const void* shader, std::span<const LineSetup<N>> setups,
                                   std::span<const std::uint32_t> order, const PixelRect& rect,
                                   const RenderState& state, Framebuffer& fb, bool) {
  FS fs = *static_cast<const FS*>(shader);
  for (std::uint32_t i : order) rasterize_line(setups[i], rect, state, fb, fs);
  add_counted_samples(state);
}

template <int N, typename FS>
void FragmentKernels<N, FS>::points(const void* shader, std::span<const PointSetup<N>> setups,
                                    std::span<const std::uint32_t> order, const PixelRect& rect,
                                    const RenderState& state, Framebuffer& fb, bool) {
  FS fs = *static_cast<const FS*>(shader);
  for (std::uint32_t i : order) rasterize_point(setups[i], rect, state, fb, fs);
  add_counted_samples(state);
}

template <int N>
class FragmentStage {
 public:
  // The shader must outlive the stage.
  template <typename FS>
  static FragmentStage of(const FS& shader) noexcept {
    using K = FragmentKernels<N, FS>;
    return FragmentStage(&shader, &K::triangles, &K::lines, &K::points);
  }

  // FragmentKernels' members for the bound shader.
  void draw(std::span<const TriangleSetup<N>> setups, std::span<const std::uint32_t> order,
            const PixelRect& rect, const RenderState& state, Framebuffer& fb,
            bool reference) const {
    triangles_(shader_, setups, order, rect, state, fb, reference);
  }
  void draw(std::span<const LineSetup<N>> setups, std::span<const std::uint32_t> order,
            const PixelRect& rect, const RenderState& state, Framebuffer& fb,
            bool reference) const {
    lines_(shader_, setups, order, rect, state, fb, reference);
  }
  void draw(std::span<const PointSetup<N>> setups, std::span<const std::uint32_t> order,
            const PixelRect& rect, const RenderState& state, Framebuffer& fb,
            bool reference) const {
    points_(shader_, setups, order, rect, state, fb, reference);
  }

 private:
  template <typename Setup>
  using Draw = void (*)(const void* shader, std::span<const Setup> setups,
                        std::span<const std::uint32_t> order, const PixelRect& rect,
                        const RenderState& state, Framebuffer& fb, bool reference);

  FragmentStage(const void* shader, Draw<TriangleSetup<N>> triangles, Draw<LineSetup<N>> lines,
                Draw<PointSetup<N>> points) noexcept
      : shader_(shader), triangles_(triangles), lines_(lines), points_(points) {}

  const void* shader_;
  Draw<TriangleSetup<N>> triangles_;
  Draw<LineSetup<N>> lines_;
  Draw<PointSetup<N>> points_;
};

}  // namespace facet::pipeline

// Declares, after fragment shader FS of N varyings, that its kernels and lanes are compiled in
// other translation units (one defining `template struct FragmentKernels<N, FS>;`, and one per
// SIMD form defining `template struct LanesSse<N, FS>;`, LanesAvx2 and LanesAvx512), so that
// files drawing with it do not compile them again. (A macro: the same four declarations for
// every such shader, which differ in their template arguments alone.)
#define FACET_EXTERN_FRAGMENT_STAGE(N, ...)                                  \
  extern template struct ::facet::pipeline::FragmentKernels<N, __VA_ARGS__>; \
  extern template struct ::facet::pipeline::LanesSse<N, __VA_ARGS__>;        \
  extern template struct ::facet::pipeline::LanesAvx2<N, __VA_ARGS__>;       \
  extern template struct ::facet::pipeline::LanesAvx512<N, __VA_ARGS__>
