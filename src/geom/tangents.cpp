// Per-vertex parametric derivatives from positions and texture coordinates.
#include "facet/geom/tangents.hpp"

#include <cmath>

#include "facet/core/error.hpp"

namespace facet::geom {

std::vector<SurfaceTangents> surface_tangents(const Mesh& mesh) {
  mesh.validate();
  if (mesh.texcoords.empty() && !mesh.positions.empty())
    throw Error(ErrorKind::kInvalidArgument, "tangents: the mesh has no texture coordinates");
  std::vector<SurfaceTangents> sum(mesh.positions.size());
  std::vector<float> weight(mesh.positions.size(), 0);
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    const glm::vec3 e1 = mesh.positions[b] - mesh.positions[a],
                    e2 = mesh.positions[c] - mesh.positions[a];
    const glm::vec2 d1 = mesh.texcoords[b] - mesh.texcoords[a],
                    d2 = mesh.texcoords[c] - mesh.texcoords[a];
    const float det = d1.x * d2.y - d2.x * d1.y;  // twice the texture-space area
    if (!(std::abs(det) > 1e-12f)) continue;
    // [e1 e2] = [pu pv]·[d1 d2]: solve by the inverse of the 2×2 coordinate matrix.
    const glm::vec3 pu = (e1 * d2.y - e2 * d1.y) / det, pv = (e2 * d1.x - e1 * d2.x) / det;
    const float w = std::abs(det);
    for (std::uint32_t v : {a, b, c}) {
      sum[v].pu += w * pu;
      sum[v].pv += w * pv;
      weight[v] += w;
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v)
    if (weight[v] > 0) {
      sum[v].pu /= weight[v];
      sum[v].pv /= weight[v];
    }
  return sum;
}

}  // namespace facet::geom
