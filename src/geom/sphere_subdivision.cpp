// A sphere by recursive subdivision of a polyhedron (sphere_subdivision.hpp).
#include "facet/geom/sphere_subdivision.hpp"

#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::geom {

Mesh subdivided_sphere(BasePolyhedron base, int depth) {
  if (depth < 0 || depth > 10)
    throw_invalid_argument("subdivision depth", depth, "must be in [0, 10]");
  std::vector<glm::dvec3> points;
  std::vector<std::uint32_t> triangles;
  if (base == BasePolyhedron::kTetrahedron) {
    const double s2 = std::sqrt(2.0), s6 = std::sqrt(6.0);
    points = {{0, 0, 1},
              {0, 2 * s2 / 3, -1.0 / 3},
              {-s6 / 3, -s2 / 3, -1.0 / 3},
              {s6 / 3, -s2 / 3, -1.0 / 3}};
    triangles = {0, 2, 3, 0, 3, 1, 0, 1, 2, 1, 3, 2};
  } else {
    points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    triangles = {4, 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 5, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3};
  }
  for (int level = 0; level < depth; ++level) {
    // One midpoint per edge, found by its two vertices.
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      const auto [it, added] =
          midpoints.try_emplace(key, static_cast<std::uint32_t>(points.size()));
      if (added) points.push_back(glm::normalize(points[a] + points[b]));
      return it->second;
    };
    std::vector<std::uint32_t> finer;
    finer.reserve(triangles.size() * 4);
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
      const std::uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    triangles = std::move(finer);
  }
  Mesh m;
  for (const glm::dvec3& p : points) {
    m.positions.emplace_back(p);
    m.normals.emplace_back(p);
  }
  m.indices = std::move(triangles);
  return m;
}

}  // namespace facet::geom
