// Quaternion algebra and conversions.
#include "facet/xform/quaternion.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::xform {

Quaternion operator*(const Quaternion& a, const Quaternion& b) noexcept {
  // (w1, v1)(w2, v2) = (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2)
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quaternion conjugate(const Quaternion& q) noexcept {
  return {q.w, -q.x, -q.y, -q.z};
}

double dot(const Quaternion& a, const Quaternion& b) noexcept {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

double norm(const Quaternion& q) noexcept {
  return std::sqrt(dot(q, q));
}

Quaternion normalize(const Quaternion& q) {
  const double n = norm(q);
  if (!(n > 0) || !std::isfinite(n)) {
    throw Error(ErrorKind::kInvalidArgument, "quaternion: cannot normalize a zero quaternion");
  }
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

Quaternion inverse(const Quaternion& q) {
  const double n2 = dot(q, q);
  if (!(n2 > 0)) throw Error(ErrorKind::kInvalidArgument, "quaternion: zero has no inverse");
  const Quaternion c = conjugate(q);
  return {c.w / n2, c.x / n2, c.y / n2, c.z / n2};
}

Quaternion from_axis_angle(glm::dvec3 axis, double radians) {
  const double len = glm::length(axis);
  if (!(len > 0) || !std::isfinite(len)) {
    throw_invalid_argument("axis", str_cat("(", axis.x, ", ", axis.y, ", ", axis.z, ")"),
                           "must be non-zero and finite");
  }
  const glm::dvec3 v = axis / len * std::sin(radians / 2);
  return {std::cos(radians / 2), v.x, v.y, v.z};
}

Quaternion from_matrix(const glm::dmat3& m) noexcept {
  // Elements by (row, col): m[col][row].
  const double m00 = m[0][0], m11 = m[1][1], m22 = m[2][2];
  const double trace = m00 + m11 + m22;
  Quaternion q;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const double s = 2 * std::sqrt(std::max(0.0, 1 + trace));  // s = 4w
    q = {s / 4, (m[1][2] - m[2][1]) / s, (m[2][0] - m[0][2]) / s, (m[0][1] - m[1][0]) / s};
  } else if (m00 >= m11 && m00 >= m22) {
    const double s = 2 * std::sqrt(std::max(0.0, 1 + m00 - m11 - m22));  // s = 4x
    q = {(m[1][2] - m[2][1]) / s, s / 4, (m[1][0] + m[0][1]) / s, (m[2][0] + m[0][2]) / s};
  } else if (m11 >= m22) {
    const double s = 2 * std::sqrt(std::max(0.0, 1 + m11 - m00 - m22));  // s = 4y
    q = {(m[2][0] - m[0][2]) / s, (m[1][0] + m[0][1]) / s, s / 4, (m[2][1] + m[1][2]) / s};
  } else {
    const double s = 2 * std::sqrt(std::max(0.0, 1 + m22 - m00 - m11));  // s = 4z
    q = {(m[0][1] - m[1][0]) / s, (m[2][0] + m[0][2]) / s, (m[2][1] + m[1][2]) / s, s / 4};
  }
  return q.w < 0 ? Quaternion{-q.w, -q.x, -q.y, -q.z} : q;
}

glm::dmat3 to_matrix3(const Quaternion& q0) {
  const Quaternion q = normalize(q0);
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  // Columns of the rotation matrix.
  return glm::dmat3(glm::dvec3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)),
                    glm::dvec3(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)),
                    glm::dvec3(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)));
}

glm::dmat4 to_matrix(const Quaternion& q) {
  return glm::dmat4(to_matrix3(q));
}

glm::dvec3 rotate(const Quaternion& q, glm::dvec3 v) {
  const Quaternion u = normalize(q);
  const Quaternion r = u * Quaternion{0, v.x, v.y, v.z} * conjugate(u);
  return r.vector();
}

Quaternion slerp(const Quaternion& a0, const Quaternion& b0, double t) {
  const Quaternion a = normalize(a0);
  Quaternion b = normalize(b0);
  double cos_omega = dot(a, b);
  // q and −q are the same rotation; take the one on the shorter arc.
  if (cos_omega < 0) {
    b = {-b.w, -b.x, -b.y, -b.z};
    cos_omega = -cos_omega;
  }
  double ka, kb;
  if (cos_omega > 1 - 1e-9) {
    ka = 1 - t;
    kb = t;
  } else {
    const double omega = std::acos(std::min(cos_omega, 1.0));
    const double s = std::sin(omega);
    ka = std::sin((1 - t) * omega) / s;
    kb = std::sin(t * omega) / s;
  }
  return normalize(
      {ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z});
}

}  // namespace facet::xform
