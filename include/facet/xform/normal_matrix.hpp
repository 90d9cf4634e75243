// The normal matrix: normals transform by the inverse transpose of the model-view's upper 3×3
// part, so that they stay perpendicular to surfaces under non-uniform scaling and shear (the
// matrix itself would tilt them). For a rotation it is the rotation itself.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace facet::xform {

inline glm::mat3 normal_matrix(const glm::mat4& modelview) noexcept {
  return glm::transpose(glm::inverse(glm::mat3(modelview)));
}

}  // namespace facet::xform
