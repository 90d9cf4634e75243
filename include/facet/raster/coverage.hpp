// Coverage — what an antialiased fill produces: for each pixel of a row, the fraction f ∈ [0, 1]
// of it inside the shape. Painting blends the shape's colour P over the background B as
// pixel = P·f + B·(1 − f) (area sampling).
#pragma once

#include <cmath>
#include <functional>
#include <span>

#include "facet/raster/polygon_fill.hpp"

namespace facet::raster {

// A run of pixels [x0, x1) on row y: either each with its own coverage (`coverage` holds
// x1 − x0 values, valid only during the call) or, where `coverage` is empty, all with the same
// value `constant` — the interior of a shape, which painting can fill without blending. Rows
// arrive bottom to top, runs left to right.
struct CoverageRun {
  int y = 0, x0 = 0, x1 = 0;
  std::span<const float> coverage;
  float constant = 0;

  float value(int i) const noexcept {
    return coverage.empty() ? constant : coverage[static_cast<std::size_t>(i)];
  }
};
using CoverageRow = std::function<void(const CoverageRun&)>;

// The coverage of a pixel from its accumulated signed area a (the winding number integrated over
// the pixel): non-zero clamps |a| to 1; even-odd folds it so that winding 2 counts as outside.
inline float fold_coverage(float a, FillRule rule) noexcept {
  a = std::abs(a);
  if (rule == FillRule::kNonZero) return a < 1.0f ? a : 1.0f;
  a = std::fmod(a, 2.0f);
  return a > 1.0f ? 2.0f - a : a;
}

}  // namespace facet::raster
