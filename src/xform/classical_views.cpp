// Multiview, axonometric, oblique and n-point perspective projections.
#include "facet/xform/classical_views.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/xform/matrix_rows.hpp"
#include "facet/xform/projection.hpp"
#include "facet/xform/transform3d.hpp"

namespace facet::xform {

glm::dmat4 orthographic_z0() {
  return scale(glm::dvec3(1, 1, 0));
}

glm::dmat4 multiview(Multiview view) {
  switch (view) {
    case Multiview::kTop:
      return orthographic_z0() * rotate_x(std::numbers::pi / 2);
    case Multiview::kSide:
      return orthographic_z0() * rotate_y(-std::numbers::pi / 2);
    case Multiview::kFront:
      break;
  }
  return orthographic_z0();
}

glm::dmat4 oblique(double alpha, double phi) {
  if (!(alpha > 0 && alpha < std::numbers::pi / 2) || !std::isfinite(phi)) {
    throw_invalid_argument("alpha", alpha * 180 / std::numbers::pi, "must be in (0, 90) degrees");
  }
  const double l = 1 / std::tan(alpha);
  return rows4({1, 0, l * std::cos(phi), 0}, {0, 1, l * std::sin(phi), 0}, {0, 0, 0, 0},
               {0, 0, 0, 1});
}

glm::dmat4 cavalier(double phi) {
  return oblique(std::numbers::pi / 4, phi);
}
glm::dmat4 cabinet(double phi) {
  return oblique(std::atan(2.0), phi);
}

glm::dmat4 axonometric(double theta_y, double phi_x) {
  return orthographic_z0() * rotate_x(phi_x) * rotate_y(theta_y);
}

glm::dvec3 foreshortening(const glm::dmat4& m) {
  return {glm::length(glm::dvec2(m[0])), glm::length(glm::dvec2(m[1])),
          glm::length(glm::dvec2(m[2]))};
}

AxonometricAngles isometric_angles() {
  return {std::numbers::pi / 4, std::asin(1 / std::sqrt(3.0))};
}

AxonometricAngles dimetric_angles(double fz) {
  if (!(fz > 0 && fz < std::sqrt(2.0))) {
    throw_invalid_argument("fz", fz, "a dimetric foreshortening factor must be in (0, sqrt 2)");
  }
  return {std::asin(std::sqrt(fz * fz / (2 - fz * fz))), std::asin(fz / std::sqrt(2.0))};
}

AxonometricAngles trimetric_angles(double fx, double fy) {
  const double cos2_theta = (fx * fx + fy * fy - 1) / (fy * fy);
  if (!(fx > 0 && fy > 0 && fy <= 1) || !(cos2_theta >= 0 && cos2_theta <= 1)) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("trimetric: no rotation gives foreshortening fx = ", fx, ", fy = ", fy,
                        " (need 0 < fy <= 1 and 1 - fy^2 <= fx^2 <= 1)"));
  }
  return {std::acos(std::sqrt(cos2_theta)), std::acos(fy)};
}

glm::dmat4 n_point_perspective(double d, double theta_y, double phi_x) {
  return simple_perspective(d) * rotate_x(phi_x) * rotate_y(theta_y);
}

std::optional<glm::dvec2> vanishing_point(const glm::dmat4& m, glm::dvec3 direction) {
  const glm::dvec4 p = m * glm::dvec4(direction, 0);
  const double scale = glm::length(glm::dvec3(p)) + 1.0;
  if (std::abs(p.w) <= 1e-12 * scale) return std::nullopt;
  return glm::dvec2(p.x / p.w, p.y / p.w);
}

int principal_vanishing_points(const glm::dmat4& m) {
  int n = 0;
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 d(0);
    d[axis] = 1;
    n += vanishing_point(m, d).has_value();
  }
  return n;
}

}  // namespace facet::xform
