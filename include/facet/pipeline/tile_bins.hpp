// Tile bins: the 64×64-pixel tiles of a framebuffer and, for each, the triangles (by index, in
// submission order) whose bounding boxes reach it. Storage is kept between frames.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

inline constexpr int kTileSize = 64;

class TileBins {
 public:
  // Lays out the tiles of a width × height target; keeps the bins' storage.
  void reset(int width, int height);
  void add(std::uint32_t triangle, const PixelRect& bounds);
  // The tiles that hold at least one triangle, in order.
  const std::vector<std::uint32_t>& occupied() const noexcept { return occupied_; }
  std::span<const std::uint32_t> triangles(std::uint32_t tile) const noexcept {
    return bins_[tile];
  }
  PixelRect tile_rect(std::uint32_t tile) const noexcept;
  std::uint32_t tile_count() const noexcept { return static_cast<std::uint32_t>(columns_ * rows_); }
  void clear();

 private:
  int columns_ = 0, rows_ = 0;
  std::vector<std::vector<std::uint32_t>> bins_;
  std::vector<std::uint32_t> occupied_;
};

}  // namespace facet::pipeline
