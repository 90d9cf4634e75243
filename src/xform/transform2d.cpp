// The 2D transformation matrices of the texts, in column-vector form.
#include "facet/xform/transform2d.hpp"

#include <cmath>

#include "facet/core/error.hpp"
#include "facet/xform/matrix_rows.hpp"

namespace facet::xform {
namespace {

glm::dmat3 rows(double a, double b, double c, double d, double e, double f, double g, double h,
                double i) {
  return rows3({a, b, c}, {d, e, f}, {g, h, i});
}

}  // namespace

glm::dmat3 translate(glm::dvec2 d) {
  return rows(1, 0, d.x, 0, 1, d.y, 0, 0, 1);
}

glm::dmat3 scale(glm::dvec2 s) {
  return rows(s.x, 0, 0, 0, s.y, 0, 0, 0, 1);
}

glm::dmat3 scale(glm::dvec2 s, glm::dvec2 p) {
  return translate(p) * scale(s) * translate(-p);
}

glm::dmat3 rotate(double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return rows(c, -s, 0, s, c, 0, 0, 0, 1);
}

glm::dmat3 rotate(double radians, glm::dvec2 pivot) {
  return translate(pivot) * rotate(radians) * translate(-pivot);
}

glm::dmat3 shear_x(double a, double y_ref) {
  return rows(1, a, -a * y_ref, 0, 1, 0, 0, 0, 1);
}

glm::dmat3 shear_y(double b, double x_ref) {
  return rows(1, 0, 0, b, 1, -b * x_ref, 0, 0, 1);
}

glm::dmat3 reflect_x_axis() {
  return scale({1, -1});
}
glm::dmat3 reflect_y_axis() {
  return scale({-1, 1});
}
glm::dmat3 reflect_origin() {
  return scale({-1, -1});
}
glm::dmat3 reflect_y_equals_x() {
  return rows(0, 1, 0, 1, 0, 0, 0, 0, 1);
}
glm::dmat3 reflect_y_equals_minus_x() {
  return rows(0, -1, 0, -1, 0, 0, 0, 0, 1);
}

glm::dmat3 reflect_line(double m, double b) {
  if (!std::isfinite(m) || !std::isfinite(b)) {
    throw_invalid_argument("line", str_cat("y = ", m, "x + ", b),
                           "slope and intercept must be finite");
  }
  // Move the line through the origin, rotate it onto the x axis, reflect, and undo both:
  // T(0, b)·R(θ)·Mx·R(−θ)·T(0, −b) with tan θ = m.
  const double theta = std::atan(m);
  return translate({0, b}) * rotate(theta) * reflect_x_axis() * rotate(-theta) * translate({0, -b});
}

glm::dvec2 transform_point(const glm::dmat3& m, glm::dvec2 p) {
  const glm::dvec3 q = m * glm::dvec3(p, 1.0);
  return glm::dvec2(q) / q.z;
}

}  // namespace facet::xform
