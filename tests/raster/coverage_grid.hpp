// Coverage runs collected into a dense grid, for tests that check pixel values or sum areas.
#pragma once

#include <vector>

#include "facet/raster/coverage.hpp"

namespace facet::raster::testing {

class CoverageGrid {
 public:
  CoverageGrid(int width, int height)
      : width_(width), values_(static_cast<std::size_t>(width) * height, 0.0f) {}

  // The sink to pass to a rasterizer.
  CoverageRow sink() {
    return [this](const CoverageRun& run) {
      for (int x = run.x0; x < run.x1; ++x) {
        values_[static_cast<std::size_t>(run.y) * width_ + x] = run.value(x - run.x0);
      }
    };
  }
  float operator()(int x, int y) const { return values_[static_cast<std::size_t>(y) * width_ + x]; }
  const std::vector<float>& values() const noexcept { return values_; }
  double total() const {
    double sum = 0;
    for (float f : values_) sum += f;
    return sum;
  }

 private:
  int width_;
  std::vector<float> values_;
};

}  // namespace facet::raster::testing
