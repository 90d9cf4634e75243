// Coarse depth culling for the lane rasterizer: a tile's 8×8-pixel blocks each keep an upper
// bound on the depths stored in them, and a triangle's lower bound on the depths it would give a
// block decides, before any pixel of the block is tested, that none of them can pass a LESS or
// LEQUAL depth test (hierarchical z in one level).
//
// The bounds are exact rather than estimated: a block's bound is the largest depth stored in it,
// recomputed from the depth buffer when a triangle first meets the block after another one wrote
// there, and the triangle's lower bound allows for every rounding the rasterizer does (the float
// plane evaluation, polygon offset, D24 quantization). So culling never changes a pixel.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "facet/core/lanes.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/tile_bins.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

// One tile's block bounds, for the primitives one worker draws into it. Only the lane
// rasterizer reads them; any other path that writes the tile's depths calls invalidate().
class DepthBounds {
 public:
  static constexpr int kBlock = 8;
  static constexpr int kBlocks = kTileSize / kBlock;  // per side

  // For the tile that `owned` (its pixels inside the target) lies in.
  explicit DepthBounds(const PixelRect& owned) noexcept
      : owned_(owned), x0_(owned.x0 - owned.x0 % kTileSize), y0_(owned.y0 - owned.y0 % kTileSize) {}

  // The block of pixel (x, y), which lies in the tile.
  int block(int x, int y) const noexcept {
    static_assert(kBlock == 8 && kBlocks == 8);
    return static_cast<int>((static_cast<unsigned>(y - y0_) >> 3) * 8 +
                            (static_cast<unsigned>(x - x0_) >> 3));
  }
  // Block b's top-left pixel.
  int block_x(int b) const noexcept { return x0_ + (b & (kBlocks - 1)) * kBlock; }
  int block_y(int b) const noexcept { return y0_ + (b >> 3) * kBlock; }

  // The largest depth stored in block b's owned pixels (NaNs left out: they pass no LESS or
  // LEQUAL test), recomputed if a primitive wrote there since it was last known.
  float bound(int b, const float* depth, std::size_t width) noexcept {
    const std::uint64_t bit = std::uint64_t{1} << b;
    if ((stale_ & bit) != 0) {
      bounds_[static_cast<std::size_t>(b)] = largest(b, depth, width);
      stale_ &= ~bit;
    }
    return bounds_[static_cast<std::size_t>(b)];
  }

  // The current primitive may have written block b's depths, or those of the blocks `r` (inside
  // the tile) reaches.
  static_assert(kBlocks == 8, "a row of blocks is a byte of the masks");
  void wrote(int b) noexcept { written_ |= std::uint64_t{1} << b; }
  void wrote(const PixelRect& r) noexcept {
    if (r.empty()) return;
    // The blocks of columns c0..c1 in one row of blocks, repeated in rows r0..r1 (one byte per
    // row: the product has no carries).
    const int c0 = (r.x0 - x0_) >> 3, c1 = (r.x1 - 1 - x0_) >> 3;
    const int r0 = (r.y0 - y0_) >> 3, r1 = (r.y1 - 1 - y0_) >> 3;
    const std::uint64_t columns = (std::uint64_t{2} << c1) - (std::uint64_t{1} << c0);
    const std::uint64_t rows = (std::uint64_t{0x0101010101010101} >> (8 * (7 - (r1 - r0))))
                               << (8 * r0);
    written_ |= columns * rows;
  }
  // The current primitive is done: the blocks it wrote are recomputed when next asked for.
  // (A primitive never culls against its own writes, which only lower LESS/LEQUAL bounds.)
  void end_primitive() noexcept {
    stale_ |= written_;
    written_ = 0;
  }
  // Depths changed anywhere in the tile.
  void invalidate() noexcept { stale_ = ~std::uint64_t{0}; }

 private:
  float largest(int b, const float* depth, std::size_t width) const noexcept {
    const int x0 = std::max(block_x(b), owned_.x0), x1 = std::min(block_x(b) + kBlock, owned_.x1);
    const int y0 = std::max(block_y(b), owned_.y0), y1 = std::min(block_y(b) + kBlock, owned_.y1);
    float m = -INFINITY;
    if (x1 - x0 == kBlock) {  // a whole row of the block: two four-lane loads
      simd::F4 lo = simd::F4{} + m, hi = lo;
      for (int y = y0; y < y1; ++y) {
        const float* row = depth + static_cast<std::size_t>(y) * width + x0;
        simd::F4 a, c;
        std::memcpy(&a, row, sizeof a);
        std::memcpy(&c, row + 4, sizeof c);
        lo = simd::max(a, lo);  // a NaN in a leaves lo
        hi = simd::max(c, hi);
      }
      for (int i = 0; i < 4; ++i) m = simd::max(lo[i], simd::max(hi[i], m));
      return m;
    }
    for (int y = y0; y < y1; ++y) {
      const float* row = depth + static_cast<std::size_t>(y) * width;
      for (int x = x0; x < x1; ++x) m = simd::max(row[x], m);
    }
    return m;
  }

  PixelRect owned_;
  int x0_, y0_;  // the tile's top-left pixel
  std::uint64_t stale_ = ~std::uint64_t{0}, written_ = 0;
  std::array<float, kBlocks * kBlocks> bounds_{};
};

// A lower bound on the depth the lane rasterizer stores for any pixel of a triangle's that lies
// in a given 8×8 block: the triangle's depth plane in doubles at the block's centre, less its
// slopes over the block's half-width, never below the triangle's smallest vertex depth, less a
// margin that covers the float evaluation (f0 + λ1·d1 + λ2·d2 + offset, each |λ| ≤ 1 on covered
// pixels: a few roundings of at most 2⁻²⁴ of the terms' sum) and D24's rounding (2⁻²⁵).
template <int N>
class TriangleDepthFloor {
 public:
  TriangleDepthFloor() = default;  // for no triangle: below() must not be asked
  TriangleDepthFloor(const TriangleSetup<N>& t, bool d24) noexcept : t_(&t), d24_(d24) {
    const double ia = t.inv_area, d1 = t.z.d1, d2 = t.z.d2;
    base_ = static_cast<double>(t.z.f0) + static_cast<double>(t.depth_offset);
    // Depth per pixel across and down.
    slope_ =
        (std::abs(ia * (d1 * static_cast<double>(t.a[1]) + d2 * static_cast<double>(t.a[2]))) +
         std::abs(ia * (d1 * static_cast<double>(t.b[1]) + d2 * static_cast<double>(t.b[2])))) *
        kSubpixel;
    lowest_vertex_ = base_ + std::min({0.0, d1, d2});
    margin_ = (std::abs(static_cast<double>(t.z.f0)) +
               std::abs(static_cast<double>(t.depth_offset)) + std::abs(d1) + std::abs(d2)) *
                  0x1p-19 +
              0x1p-23;
  }

  // For the block whose top-left pixel is (x, y).
  double below(int x, int y) const noexcept {
    // The block's pixel centres span ±3.5 pixels about (x + 4, y + 4), in 1/256 pixel.
    constexpr std::int64_t kCentre = DepthBounds::kBlock / 2 * kSubpixel;
    const std::int64_t px = x * kSubpixel + kCentre, py = y * kSubpixel + kCentre;
    const TriangleSetup<N>& t = *t_;
    const auto e1 = static_cast<double>(t.a[1] * px + t.b[1] * py + t.c[1]);
    const auto e2 = static_cast<double>(t.a[2] * px + t.b[2] * py + t.c[2]);
    const double ia = t.inv_area;
    const double centre = base_ + ia * (e1 * t.z.d1 + e2 * t.z.d2);
    const double low = std::max(centre - 3.5 * slope_, lowest_vertex_) - margin_;
    return d24_ ? std::min(low, 1.0) : low;  // D24 stores at most 1
  }

  // Whether no pixel of the block can pass the depth test kFunc against stored depths at most
  // `bound` (never, for functions other than LESS and LEQUAL).
  template <CompareFunc kFunc>
  bool culls(int x, int y, float bound) const noexcept {
    if constexpr (kFunc == CompareFunc::kLess)
      return below(x, y) >= bound;
    else if constexpr (kFunc == CompareFunc::kLessEqual)
      return below(x, y) > bound;
    else
      return false;
  }

 private:
  const TriangleSetup<N>* t_ = nullptr;
  bool d24_ = false;
  double base_ = 0, slope_ = 0, lowest_vertex_ = 0, margin_ = 0;
};

}  // namespace facet::pipeline
