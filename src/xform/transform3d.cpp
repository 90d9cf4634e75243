// The 3D transformation matrices, built from rows so they read like the texts.
#include "facet/xform/transform3d.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/xform/matrix_rows.hpp"

namespace facet::xform {

glm::dmat4 translate(glm::dvec3 d) {
  return rows4({1, 0, 0, d.x}, {0, 1, 0, d.y}, {0, 0, 1, d.z}, {0, 0, 0, 1});
}

glm::dmat4 scale(glm::dvec3 s) {
  return rows4({s.x, 0, 0, 0}, {0, s.y, 0, 0}, {0, 0, s.z, 0}, {0, 0, 0, 1});
}

glm::dmat4 scale(glm::dvec3 s, glm::dvec3 p) {
  return translate(p) * scale(s) * translate(-p);
}

glm::dmat4 rotate_x(double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return rows4({1, 0, 0, 0}, {0, c, -s, 0}, {0, s, c, 0}, {0, 0, 0, 1});
}

glm::dmat4 rotate_y(double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return rows4({c, 0, s, 0}, {0, 1, 0, 0}, {-s, 0, c, 0}, {0, 0, 0, 1});
}

glm::dmat4 rotate_z(double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return rows4({c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1});
}

glm::dmat4 shear_x3(double a, double b) {
  return rows4({1, 0, 0, 0}, {a, 1, 0, 0}, {b, 0, 1, 0}, {0, 0, 0, 1});
}

glm::dmat4 shear_y3(double a, double b) {
  return rows4({1, a, 0, 0}, {0, 1, 0, 0}, {0, b, 1, 0}, {0, 0, 0, 1});
}

glm::dmat4 shear_z3(double a, double b) {
  return rows4({1, 0, a, 0}, {0, 1, b, 0}, {0, 0, 1, 0}, {0, 0, 0, 1});
}

glm::dmat4 reflect_plane(glm::dvec3 normal, double d) {
  const double len = glm::length(normal);
  if (!(len > 0) || !std::isfinite(len) || !std::isfinite(d)) {
    throw_invalid_argument("plane normal",
                           str_cat("(", normal.x, ", ", normal.y, ", ", normal.z, ")"),
                           "must be finite and non-zero");
  }
  const glm::dvec3 n = normal / len;
  const double dist = d / len;  // the plane is n̂·p = dist
  glm::dmat4 m(1.0);
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) m[col][row] -= 2 * n[row] * n[col];
    m[3][col] = 2 * dist * n[col];  // p' = p − 2(n̂·p − dist)n̂
  }
  return m;
}

glm::dmat4 reflect_origin3() {
  return scale(glm::dvec3(-1));
}

glm::dmat4 instance_transform(glm::dvec3 size, const glm::dmat3& orientation, glm::dvec3 location) {
  return translate(location) * glm::dmat4(orientation) * scale(size);
}

glm::dvec3 transform_point(const glm::dmat4& m, glm::dvec3 p) {
  const glm::dvec4 q = m * glm::dvec4(p, 1.0);
  return glm::dvec3(q) / q.w;
}

glm::dvec3 transform_vector(const glm::dmat4& m, glm::dvec3 v) {
  return glm::dvec3(m * glm::dvec4(v, 0.0));
}

}  // namespace facet::xform
