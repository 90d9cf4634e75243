// The planar projected-shadow matrix.
#include "facet/xform/shadow.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "facet/core/error.hpp"

namespace facet::xform {

glm::dmat4 projected_shadow(glm::dvec4 plane, glm::dvec4 light) {
  const double d = glm::dot(plane, light);
  if (std::abs(d) <= 1e-12 * glm::length(plane) * glm::length(light) || !std::isfinite(d)) {
    throw Error(ErrorKind::kInvalidArgument,
                "projected shadow: the light lies on (or shines parallel to) the plane");
  }
  return d * glm::dmat4(1.0) - glm::outerProduct(light, plane);
}

}  // namespace facet::xform
