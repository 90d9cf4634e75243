// Timing the hidden-surface methods against the number of polygons: random triangles over the
// window whose sizes shrink as their number grows, so the covered area (three layers deep on
// average) stays the same and only the polygon count changes.
#pragma once

#include <optional>
#include <vector>

#include "facet/core/image.hpp"
#include "facet/hsr/hsr_renderer.hpp"

namespace facet::bench {

hsr::HsrScene hsr_workload(int count, int width, int height, unsigned seed = 1);

struct HsrTimings {
  std::vector<int> counts;
  std::vector<hsr::HsrMethod> methods;
  // seconds[m][c]: method m at counts[c]; empty where skipped (the smaller count took too long).
  std::vector<std::vector<std::optional<double>>> seconds;
};

// Each method at each count (the best of `repeats` runs), skipping larger counts for a method
// once one run took over `budget_seconds`.
HsrTimings time_hsr(const std::vector<int>& counts, const std::vector<hsr::HsrMethod>& methods,
                    int width, int height, int repeats, double budget_seconds);

// The exponent k of time ∝ nᵏ: the least-squares slope of log t against log n over the timed
// counts but the smallest (where fixed costs dominate); nullopt with fewer than two.
std::optional<double> growth_exponent(const std::vector<int>& counts,
                                      const std::vector<std::optional<double>>& seconds);

// The timings as a log–log chart: one line per method, a legend, decades on both axes.
ImageRgba8 hsr_chart(const HsrTimings& t, int width = 800, int height = 500);

}  // namespace facet::bench
