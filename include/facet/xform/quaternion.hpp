// Quaternions q = w + x·i + y·j + z·k for rotations: from an axis and angle or a rotation
// matrix, to a matrix, the Hamilton product, and spherical linear interpolation.
//
// A unit quaternion (cos θ/2, sin θ/2·u) rotates by θ about the unit axis u: v' = q·v·q*.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace facet::xform {

struct Quaternion {
  double w = 1, x = 0, y = 0, z = 0;

  glm::dvec3 vector() const noexcept { return {x, y, z}; }
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};

Quaternion operator*(const Quaternion& a, const Quaternion& b) noexcept;  // Hamilton product
Quaternion conjugate(const Quaternion& q) noexcept;
double norm(const Quaternion& q) noexcept;
double dot(const Quaternion& a, const Quaternion& b) noexcept;
// Throws for the zero quaternion.
Quaternion normalize(const Quaternion& q);
Quaternion inverse(const Quaternion& q);

Quaternion from_axis_angle(glm::dvec3 axis, double radians);
// From a rotation matrix (Shepperd's method: divide by the largest of 4w², 4x², 4y², 4z²).
Quaternion from_matrix(const glm::dmat3& rotation) noexcept;
glm::dmat3 to_matrix3(const Quaternion& q);
glm::dmat4 to_matrix(const Quaternion& q);
glm::dvec3 rotate(const Quaternion& q, glm::dvec3 v);

// Constant-speed interpolation along the shorter great arc from a (t = 0) to b (t = 1); both are
// normalized first. Nearly parallel inputs fall back to normalized linear interpolation.
Quaternion slerp(const Quaternion& a, const Quaternion& b, double t);

}  // namespace facet::xform
