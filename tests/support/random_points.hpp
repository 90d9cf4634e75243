// Seeded random points for property tests of curves and surfaces: the same points on every run.
#pragma once

#include <random>
#include <vector>

#include <glm/vec3.hpp>

namespace facet::testing {

// n points uniformly in the cube [−extent, extent]³.
inline std::vector<glm::dvec3> random_points(int n, unsigned seed, double extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> c(-extent, extent);
  std::vector<glm::dvec3> p;
  for (int i = 0; i < n; ++i) p.push_back({c(rng), c(rng), c(rng)});
  return p;
}

}  // namespace facet::testing
