// Mesh validation and bounds.
#include "facet/geom/mesh.hpp"

#include <cmath>

#include <glm/common.hpp>

#include "facet/core/error.hpp"

namespace facet::geom {

void Mesh::validate() const {
  if (!colors.empty() && colors.size() != positions.size())
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("mesh: ", colors.size(), " colours for ", positions.size(), " positions"));
  if (!normals.empty() && normals.size() != positions.size())
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("mesh: ", normals.size(), " normals for ", positions.size(), " positions"));
  if (!texcoords.empty() && texcoords.size() != positions.size())
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("mesh: ", texcoords.size(), " texture coordinates for ", positions.size(),
                        " positions"));
  if (indices.size() % 3 != 0)
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("mesh: ", indices.size(), " indices is not a whole number of triangles"));
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= positions.size())
      throw Error(ErrorKind::kInvalidArgument,
                  str_cat("mesh: index ", indices[i], " (at ", i, ") is past the ",
                          positions.size(), " positions"));
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3 p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(ErrorKind::kInvalidArgument, str_cat("mesh: position ", i, " is not finite"));
  }
}

Bounds3 Mesh::bounds() const noexcept {
  if (positions.empty()) return {};
  Bounds3 b{positions[0], positions[0]};
  for (const glm::vec3& p : positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

}  // namespace facet::geom
