// Composition and decomposition of Euler angles for any order, by axis indices and the parity of
// the order, so that one formula serves all twelve.
#include "facet/xform/euler.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "facet/xform/axis_rotation.hpp"

namespace facet::xform {
namespace {

struct Axes {
  int i, j, k;    // first, second, and the remaining axis
  bool repeated;  // proper Euler order: the third rotation is about i again
  double s;       // +1 if (i, j, k) is an even permutation of (0, 1, 2), else −1
};

constexpr std::array kOrders{EulerOrder::kXYZ, EulerOrder::kXZY, EulerOrder::kYXZ,
                             EulerOrder::kYZX, EulerOrder::kZXY, EulerOrder::kZYX,
                             EulerOrder::kXYX, EulerOrder::kXZX, EulerOrder::kYXY,
                             EulerOrder::kYZY, EulerOrder::kZXZ, EulerOrder::kZYZ};

Axes axes_of(EulerOrder order) noexcept {
  const std::string_view name = to_string(order);
  const int i = name[0] - 'X', j = name[1] - 'X';
  const int k = 3 - i - j;
  const bool even = (j - i + 3) % 3 == 1;  // (0,1,2), (1,2,0), (2,0,1)
  return {i, j, k, name[2] == name[0], even ? 1.0 : -1.0};
}

glm::dmat3 axis_rotation(int axis, double radians) {
  glm::dvec3 a(0);
  a[axis] = 1;
  return rodrigues(radians, a);
}

}  // namespace

std::string_view to_string(EulerOrder order) noexcept {
  switch (order) {
    case EulerOrder::kXYZ:
      return "XYZ";
    case EulerOrder::kXZY:
      return "XZY";
    case EulerOrder::kYXZ:
      return "YXZ";
    case EulerOrder::kYZX:
      return "YZX";
    case EulerOrder::kZXY:
      return "ZXY";
    case EulerOrder::kZYX:
      return "ZYX";
    case EulerOrder::kXYX:
      return "XYX";
    case EulerOrder::kXZX:
      return "XZX";
    case EulerOrder::kYXY:
      return "YXY";
    case EulerOrder::kYZY:
      return "YZY";
    case EulerOrder::kZXZ:
      return "ZXZ";
    case EulerOrder::kZYZ:
      return "ZYZ";
  }
  return "XYZ";
}

std::optional<EulerOrder> parse_euler_order(std::string_view name) noexcept {
  std::string upper(name);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (EulerOrder o : kOrders) {
    if (to_string(o) == upper) return o;
  }
  return std::nullopt;
}

std::span<const EulerOrder> all_euler_orders() noexcept {
  return kOrders;
}

glm::dmat3 euler_to_matrix(EulerOrder order, glm::dvec3 angles) noexcept {
  const Axes a = axes_of(order);
  return axis_rotation(a.i, angles.x) * axis_rotation(a.j, angles.y) *
         axis_rotation(a.repeated ? a.i : a.k, angles.z);
}

glm::dvec3 matrix_to_euler(EulerOrder order, const glm::dmat3& m) noexcept {
  const auto [i, j, k, repeated, s] = axes_of(order);
  auto at = [&](int row, int col) { return m[col][row]; };
  double a, b, c;
  if (!repeated) {
    // M = Ri(a)·Rj(b)·Rk(c): M(i,k) = s·sin b, and the rest of row i and column k give c and a.
    const double sb = std::clamp(s * at(i, k), -1.0, 1.0);
    b = std::asin(sb);
    if (std::abs(sb) < 1 - 1e-12) {
      a = std::atan2(-s * at(j, k), at(k, k));
      c = std::atan2(-s * at(i, j), at(i, i));
    } else {
      // Gimbal lock: only a ± c is determined. With c = 0, column j of M is Ri(a)·e_j.
      c = 0;
      a = std::atan2(s * at(k, j), at(j, j));
    }
  } else {
    // M = Ri(a)·Rj(b)·Ri(c): M(i,i) = cos b, row i and column i give c and a.
    const double sin_b = std::hypot(at(i, j), at(i, k));
    b = std::atan2(sin_b, at(i, i));
    if (sin_b > 1e-12) {
      a = std::atan2(at(j, i), -s * at(k, i));
      c = std::atan2(at(i, j), s * at(i, k));
    } else {
      c = 0;
      a = std::atan2(s * at(k, j), at(j, j));
    }
  }
  return {a, b, c};
}

glm::dmat3 incremental_rotation(glm::dvec3 w) noexcept {
  // Columns of I + [ω]×, where [ω]× v = ω × v.
  return glm::dmat3(glm::dvec3(1, w.z, -w.y), glm::dvec3(-w.z, 1, w.x), glm::dvec3(w.y, -w.x, 1));
}

glm::dmat3 orthonormalize(const glm::dmat3& m) noexcept {
  const glm::dvec3 c0 = glm::normalize(m[0]);
  const glm::dvec3 c1 = glm::normalize(m[1] - glm::dot(m[1], c0) * c0);
  return glm::dmat3(c0, c1, glm::cross(c0, c1));
}

}  // namespace facet::xform
