// Building glm matrices row by row. glm stores and constructs matrices column by column; the
// texts print them row by row, and so does Facet's source where a matrix is written out.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace facet::xform {

inline glm::dmat4 rows4(glm::dvec4 r0, glm::dvec4 r1, glm::dvec4 r2, glm::dvec4 r3) {
  return glm::transpose(glm::dmat4(r0, r1, r2, r3));
}

inline glm::dmat3 rows3(glm::dvec3 r0, glm::dvec3 r1, glm::dvec3 r2) {
  return glm::transpose(glm::dmat3(r0, r1, r2));
}

}  // namespace facet::xform
