// Generating the benchmark triangles.
#include "bench/triangle_workload.hpp"

#include <algorithm>
#include <random>

namespace facet::bench {

std::vector<TriangleVertex> make_triangles(const TriangleWorkload& w) {
  std::mt19937 rng(w.seed);
  const double leg = std::min<double>(w.leg, std::min(w.width, w.height));
  std::uniform_real_distribution<double> x(0, w.width - leg), y(0, w.height - leg), z(-1, 1);
  std::uniform_real_distribution<float> c(0, 1);
  std::vector<TriangleVertex> v;
  v.reserve(static_cast<std::size_t>(w.count) * 3);
  for (int i = 0; i < w.count; ++i) {
    const double x0 = x(rng), y0 = y(rng);
    const auto depth = static_cast<float>(z(rng));
    const glm::vec3 corners[3] = {{x0, y0, depth}, {x0 + leg, y0, depth}, {x0, y0 + leg, depth}};
    for (const glm::vec3& p : corners) v.push_back({p, {c(rng), c(rng), c(rng), 1}});
  }
  return v;
}

}  // namespace facet::bench
