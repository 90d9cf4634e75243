// Subdividing the tetrahedron's faces.
#include "facet/proc/sierpinski_gasket.hpp"

#include "facet/core/error.hpp"

namespace facet::proc {
namespace {

void divide_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, int m, glm::vec4 color,
                     geom::Mesh& mesh) {
  if (m > 0) {
    const glm::vec3 ab = (a + b) * 0.5f, ac = (a + c) * 0.5f, bc = (b + c) * 0.5f;
    divide_triangle(a, ab, ac, m - 1, color, mesh);
    divide_triangle(c, ac, bc, m - 1, color, mesh);
    divide_triangle(b, bc, ab, m - 1, color, mesh);
    return;
  }
  for (glm::vec3 p : {a, b, c}) {
    mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
    mesh.positions.push_back(p);
    mesh.colors.push_back(color);
  }
}

}  // namespace

geom::Mesh sierpinski_gasket(int levels) {
  if (levels < 0 || levels > 8)
    throw_invalid_argument("gasket levels", levels, "must be in [0, 8]");
  const glm::vec3 v[4] = {{0.0f, 0.0f, -1.0f},
                          {0.0f, 0.942809f, 0.333333f},
                          {-0.816497f, -0.471405f, 0.333333f},
                          {0.816497f, -0.471405f, 0.333333f}};
  geom::Mesh mesh;
  divide_triangle(v[0], v[1], v[2], levels, {1, 0, 0, 1}, mesh);
  divide_triangle(v[3], v[2], v[1], levels, {0, 1, 0, 1}, mesh);
  divide_triangle(v[0], v[3], v[1], levels, {0, 0, 1, 1}, mesh);
  divide_triangle(v[0], v[2], v[3], levels, {0, 0, 0, 1}, mesh);
  return mesh;
}

}  // namespace facet::proc
