// Binning triangles into tiles by their bounding boxes.
#include "facet/pipeline/tile_bins.hpp"

#include <algorithm>

namespace facet::pipeline {

void TileBins::reset(int width, int height) {
  columns_ = (width + kTileSize - 1) / kTileSize;
  rows_ = (height + kTileSize - 1) / kTileSize;
  const auto count = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  if (bins_.size() < count) bins_.resize(count);
  clear();
}

void TileBins::add(std::uint32_t triangle, const PixelRect& b) {
  if (b.empty()) return;
  const int c0 = std::max(0, b.x0 / kTileSize), c1 = std::min(columns_ - 1, (b.x1 - 1) / kTileSize);
  const int r0 = std::max(0, b.y0 / kTileSize), r1 = std::min(rows_ - 1, (b.y1 - 1) / kTileSize);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const auto tile = static_cast<std::uint32_t>(r * columns_ + c);
      if (bins_[tile].empty()) occupied_.push_back(tile);
      bins_[tile].push_back(triangle);
    }
  }
}

PixelRect TileBins::tile_rect(std::uint32_t tile) const noexcept {
  const int c = static_cast<int>(tile) % columns_, r = static_cast<int>(tile) / columns_;
  return {c * kTileSize, r * kTileSize, (c + 1) * kTileSize, (r + 1) * kTileSize};
}

void TileBins::clear() {
  for (std::uint32_t tile : occupied_) bins_[tile].clear();
  occupied_.clear();
}

}  // namespace facet::pipeline
