// Euler angles in all twelve orders, and incremental rotation.
//
// An order names three axes applied as M = R_first(a)·R_second(b)·R_third(c): rotations about the
// moving (body) axes in the order written, or equivalently about the fixed axes in reverse order.
// Tait–Bryan orders use three different axes (XYZ …), proper Euler orders repeat the first (ZXZ …).
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace facet::xform {

enum class EulerOrder { kXYZ, kXZY, kYXZ, kYZX, kZXY, kZYX, kXYX, kXZX, kYXY, kYZY, kZXZ, kZYZ };

std::string_view to_string(EulerOrder order) noexcept;
std::optional<EulerOrder> parse_euler_order(std::string_view name) noexcept;  // "XYZ", "zxz"…
std::span<const EulerOrder> all_euler_orders() noexcept;

// angles = (a, b, c) in radians.
glm::dmat3 euler_to_matrix(EulerOrder order, glm::dvec3 angles) noexcept;
// Angles that reproduce the rotation matrix; the middle angle is in [−π/2, π/2] for Tait–Bryan and
// [0, π] for proper orders. At gimbal lock (the first and third axes aligned) c is set to 0.
glm::dvec3 matrix_to_euler(EulerOrder order, const glm::dmat3& rotation) noexcept;

// The first-order rotation for small angles ω = (θx, θy, θz): I + [ω]×. It is not exactly
// orthonormal; orthonormalize() removes the drift that accumulates when increments are chained.
glm::dmat3 incremental_rotation(glm::dvec3 small_angles) noexcept;
// Gram–Schmidt on the columns, keeping the first column's direction.
glm::dmat3 orthonormalize(const glm::dmat3& m) noexcept;

}  // namespace facet::xform
