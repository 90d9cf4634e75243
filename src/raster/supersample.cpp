// Supersampled coverage: the scan-line fill at n times the resolution, folded back per pixel.
#include "facet/raster/supersample.hpp"

#include <algorithm>

#include "facet/core/error.hpp"

namespace facet::raster {

std::vector<double> sample_weights(int n, SampleFilter filter) {
  if (n < 1 || n > 16) throw_invalid_argument("supersampling factor", n, "must be in [1, 16]");
  std::vector<double> axis(static_cast<std::size_t>(n), 1.0);
  if (filter == SampleFilter::kWeighted) {
    for (int i = 0; i < n; ++i) axis[static_cast<std::size_t>(i)] = std::min(i + 1, n - i);
  }
  double total = 0;
  for (double a : axis) total += a;
  std::vector<double> weights;
  for (double wy : axis) {
    for (double wx : axis) weights.push_back(wx * wy / (total * total));
  }
  return weights;
}

void fill_supersampled(const Path& path, FillRule rule, int width, int height, int n,
                       SampleFilter filter, const CoverageRow& row) {
  const std::vector<double> weights = sample_weights(n, filter);
  path.check_finite();
  const Bounds b = path.bounds();
  if (b.empty()) return;
  const Path scaled = path.transformed(glm::dmat3(n, 0, 0, 0, n, 0, 0, 0, 1));
  std::vector<float> coverage(static_cast<std::size_t>(width), 0.0f);
  int current = -1, first = width, last = -1;
  auto flush = [&] {
    if (last >= first) {
      row({current, first, last + 1,
           std::span<const float>(coverage).subspan(static_cast<std::size_t>(first),
                                                    static_cast<std::size_t>(last - first + 1)),
           0});
      std::fill(coverage.begin() + first, coverage.begin() + last + 1, 0.0f);
    }
    first = width;
    last = -1;
  };
  fill_path(scaled, rule, width * n, height * n, [&](const Span& s) {
    const int y = s.y / n, sub_row = s.y % n;
    if (y != current) {
      flush();
      current = y;
    }
    const double* w = &weights[static_cast<std::size_t>(sub_row * n)];
    for (int sx = s.x_begin; sx < s.x_end; ++sx) {
      coverage[static_cast<std::size_t>(sx / n)] += static_cast<float>(w[sx % n]);
    }
    first = std::min(first, s.x_begin / n);
    last = std::max(last, (s.x_end - 1) / n);
  });
  flush();
}

}  // namespace facet::raster
