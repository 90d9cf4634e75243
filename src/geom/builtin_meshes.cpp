// The colour cube and the sphere.
#include "facet/geom/builtin_meshes.hpp"

#include <cmath>
#include <numbers>

#include "facet/core/error.hpp"
#include "facet/geom/polygon_mesh.hpp"

namespace facet::geom {

PolygonMesh cube_polygons() {
  PolygonMesh m;
  m.positions = {{-0.5, -0.5, 0.5},  {-0.5, 0.5, 0.5},  {0.5, 0.5, 0.5},  {0.5, -0.5, 0.5},
                 {-0.5, -0.5, -0.5}, {-0.5, 0.5, -0.5}, {0.5, 0.5, -0.5}, {0.5, -0.5, -0.5}};
  m.faces = {{1, 0, 3, 2}, {2, 3, 7, 6}, {3, 0, 4, 7}, {6, 5, 1, 2}, {4, 5, 6, 7}, {5, 4, 0, 1}};
  return m;
}

Mesh color_cube() {
  // The texts' quad(a, b, c, d) as (a, b, c), (a, c, d): the fan from each face's first corner.
  Mesh m = triangulate(cube_polygons());
  for (const glm::vec3& p : m.positions) m.colors.emplace_back(p + 0.5f, 1.0f);
  return m;
}

Mesh uv_sphere(int slices, int stacks) {
  if (slices < 3) throw_invalid_argument("sphere slices", slices, "must be at least 3");
  if (stacks < 2) throw_invalid_argument("sphere stacks", stacks, "must be at least 2");
  Mesh m;
  auto add = [&m](glm::vec3 p) {
    m.positions.push_back(p);
    m.normals.push_back(p);
  };
  add({0, 0, 1});  // north pole, vertex 0
  for (int j = 1; j < stacks; ++j) {
    const double theta = std::numbers::pi * j / stacks;
    for (int i = 0; i < slices; ++i) {
      const double phi = 2 * std::numbers::pi * i / slices;
      add(glm::vec3(glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                               std::cos(theta))));
    }
  }
  add({0, 0, -1});  // south pole
  const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
  // Ring j (1 … stacks − 1), slice i.
  auto at = [slices](int j, int i) {
    return static_cast<std::uint32_t>(1 + (j - 1) * slices + (i % slices));
  };
  for (int i = 0; i < slices; ++i) {
    for (std::uint32_t v : {0u, at(1, i), at(1, i + 1)}) m.indices.push_back(v);
    for (int j = 1; j + 1 < stacks; ++j) {
      for (std::uint32_t v :
           {at(j, i), at(j + 1, i), at(j + 1, i + 1), at(j, i), at(j + 1, i + 1), at(j, i + 1)})
        m.indices.push_back(v);
    }
    for (std::uint32_t v : {at(stacks - 1, i), south, at(stacks - 1, i + 1)})
      m.indices.push_back(v);
  }
  return m;
}

}  // namespace facet::geom
