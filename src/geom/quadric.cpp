// The general quadric (quadric.hpp).
#include "facet/geom/quadric.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "facet/core/error.hpp"

namespace facet::geom {

Quadric Quadric::from_coefficients(double A, double B, double C, double D, double E, double F,
                                   double G, double H, double I, double J) {
  Quadric q;
  // glm is column-major: a[column][row].
  q.a[0][0] = A;
  q.a[1][1] = B;
  q.a[2][2] = C;
  q.a[0][1] = q.a[1][0] = D / 2;
  q.a[1][2] = q.a[2][1] = E / 2;
  q.a[0][2] = q.a[2][0] = F / 2;
  q.b = {G, H, I};
  q.c = J;
  return q;
}

double Quadric::value(glm::dvec3 p) const {
  return glm::dot(p, a * p) + glm::dot(b, p) + c;
}

glm::dvec3 Quadric::gradient(glm::dvec3 p) const {
  return 2.0 * (a * p) + b;
}

glm::dmat4 Quadric::homogeneous() const {
  glm::dmat4 q(a);
  q[3] = glm::dvec4(b / 2.0, c);
  q[0][3] = b.x / 2;
  q[1][3] = b.y / 2;
  q[2][3] = b.z / 2;
  return q;
}

Quadric Quadric::from_homogeneous(const glm::dmat4& m) {
  const glm::dmat4 s = 0.5 * (m + glm::transpose(m));
  Quadric q;
  q.a = glm::dmat3(s);
  q.b = 2.0 * glm::dvec3(s[3]);
  q.c = s[3][3];
  return q;
}

Quadric ellipsoid(glm::dvec3 r) {
  if (!(r.x > 0 && r.y > 0 && r.z > 0))
    throw_invalid_argument("ellipsoid radii", "", "must be positive");
  return Quadric::from_coefficients(1 / (r.x * r.x), 1 / (r.y * r.y), 1 / (r.z * r.z), 0, 0, 0, 0,
                                    0, 0, -1);
}

Quadric cylinder_z(double radius) {
  if (!(radius > 0)) throw_invalid_argument("cylinder radius", radius, "must be positive");
  return Quadric::from_coefficients(1, 1, 0, 0, 0, 0, 0, 0, 0, -radius * radius);
}

Quadric cone_z(double half_angle) {
  if (!(half_angle > 0 && half_angle < std::acos(0.0)))
    throw_invalid_argument("cone half angle", half_angle, "must be in (0, π/2)");
  const double t = std::tan(half_angle);
  return Quadric::from_coefficients(1, 1, -t * t, 0, 0, 0, 0, 0, 0, 0);
}

Quadric paraboloid_z() {
  return Quadric::from_coefficients(1, 1, 0, 0, 0, 0, 0, 0, -1, 0);
}

Quadric hyperboloid_z() {
  return Quadric::from_coefficients(1, 1, -1, 0, 0, 0, 0, 0, 0, -1);
}

Quadric transformed(const Quadric& q, const glm::dmat4& m) {
  const double det = glm::determinant(m);
  if (!(std::abs(det) > 1e-300) || !std::isfinite(det))
    throw_invalid_argument("quadric transform", "", "is not invertible");
  const glm::dmat4 inverse = glm::inverse(m);
  return Quadric::from_homogeneous(glm::transpose(inverse) * q.homogeneous() * inverse);
}

std::vector<double> intersect_parameters(const Quadric& q, glm::dvec3 p0, glm::dvec3 d) {
  const double a = glm::dot(d, q.a * d);
  const double b = 2 * glm::dot(p0, q.a * d) + glm::dot(q.b, d);
  const double c = q.value(p0);
  // Relative to the size of the terms, so a scaled quadric behaves the same.
  const double scale = std::max({std::abs(a), std::abs(b), std::abs(c), 1e-300});
  if (std::abs(a) <= 1e-14 * scale) {
    if (std::abs(b) <= 1e-14 * scale) return {};
    return {-c / b};
  }
  const double discriminant = b * b - 4 * a * c;
  if (discriminant < 0) return {};
  // The stable form: no cancellation between −b and the root.
  const double root = std::sqrt(discriminant);
  const double k = -0.5 * (b + std::copysign(root, b));
  std::vector<double> t = {k / a};
  if (k != 0) t.push_back(c / k);
  std::sort(t.begin(), t.end());
  if (t.size() == 2 && t[0] == t[1]) t.pop_back();
  return t;
}

std::optional<QuadricHit> intersect(const Quadric& q, glm::dvec3 p0, glm::dvec3 d, double t_min) {
  for (double t : intersect_parameters(q, p0, d)) {
    if (t <= t_min) continue;
    QuadricHit hit;
    hit.t = t;
    hit.point = p0 + t * d;
    const glm::dvec3 g = q.gradient(hit.point);
    const double len = glm::length(g);
    hit.normal = len > 0 ? g / len : glm::dvec3(0);
    return hit;
  }
  return std::nullopt;
}

}  // namespace facet::geom
