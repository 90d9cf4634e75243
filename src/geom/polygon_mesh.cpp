// Vertex lists, edge lists and triangle arrays (polygon_mesh.hpp).
#include "facet/geom/polygon_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "facet/core/error.hpp"

namespace facet::geom {

void PolygonMesh::validate() const {
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const glm::dvec3 p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(ErrorKind::kInvalidArgument,
                  str_cat("polygon mesh: position ", i, " is not finite"));
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::vector<std::uint32_t>& face = faces[f];
    if (face.size() < 3)
      throw Error(ErrorKind::kInvalidArgument,
                  str_cat("polygon mesh: face ", f, " has ", face.size(), " vertices"));
    for (std::size_t k = 0; k < face.size(); ++k) {
      if (face[k] >= positions.size())
        throw Error(ErrorKind::kInvalidArgument, str_cat("polygon mesh: face ", f, " uses vertex ",
                                                         face[k], " of ", positions.size()));
      if (std::find(face.begin(), face.begin() + static_cast<std::ptrdiff_t>(k), face[k]) !=
          face.begin() + static_cast<std::ptrdiff_t>(k))
        throw Error(ErrorKind::kInvalidArgument,
                    str_cat("polygon mesh: face ", f, " uses vertex ", face[k], " twice"));
    }
  }
}

EdgeList edge_list(const PolygonMesh& mesh) {
  mesh.validate();
  EdgeList out;
  out.positions = mesh.positions;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> index;
  for (const std::vector<std::uint32_t>& face : mesh.faces) {
    std::vector<std::uint32_t>& edges = out.faces.emplace_back();
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      const std::pair key{std::min(a, b), std::max(a, b)};
      const auto [it, added] = index.try_emplace(key, static_cast<std::uint32_t>(out.edges.size()));
      if (added) out.edges.push_back({key.first, key.second});
      edges.push_back(it->second);
    }
  }
  return out;
}

Mesh triangulate(const PolygonMesh& mesh) {
  mesh.validate();
  Mesh out;
  for (const glm::dvec3& p : mesh.positions) out.positions.emplace_back(p);
  for (const std::vector<std::uint32_t>& face : mesh.faces) {
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      out.indices.insert(out.indices.end(), {face[0], face[k], face[k + 1]});
  }
  return out;
}

PolygonMesh polygon_mesh(const Mesh& mesh, bool weld) {
  mesh.validate();
  PolygonMesh out;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  std::map<std::array<float, 3>, std::uint32_t> seen;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    const auto next = static_cast<std::uint32_t>(out.positions.size());
    const std::uint32_t v = weld ? seen.try_emplace({p.x, p.y, p.z}, next).first->second : next;
    if (v == next) out.positions.emplace_back(p);
    remap[i] = v;
  }
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t a = remap[mesh.indices[t]], b = remap[mesh.indices[t + 1]],
                        c = remap[mesh.indices[t + 2]];
    if (a == b || b == c || c == a) continue;  // collapsed once welded
    out.faces.push_back({a, b, c});
  }
  return out;
}

}  // namespace facet::geom
