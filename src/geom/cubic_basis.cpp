// The cubic bases' matrices (cubic_basis.hpp).
#include "facet/geom/cubic_basis.hpp"

#include <utility>

namespace facet::geom {

RationalMatrix basis_matrix(CubicBasis basis) {
  switch (basis) {
    case CubicBasis::kInterpolating: {
      // The inverse of A, whose rows are (1, u, u², u³) at u = 0, ⅓, ⅔, 1: c = A⁻¹ p.
      RationalMatrix a;
      for (int i = 0; i < 4; ++i) {
        const Rational u(i, 3);
        Rational power(1);
        for (int j = 0; j < 4; ++j) {
          a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = power;
          power = power * u;
        }
      }
      return inverse(a);
    }
    case CubicBasis::kHermite:
      return {{{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}}};
    case CubicBasis::kBezier:
      return {{{1, 0, 0, 0}, {-3, 3, 0, 0}, {3, -6, 3, 0}, {-1, 3, -3, 1}}};
    case CubicBasis::kBSpline: {
      const Rational s(1, 6);
      return {{{s, 4 * s, s, 0},
               {-3 * s, 0, 3 * s, 0},
               {3 * s, -6 * s, 3 * s, 0},
               {-1 * s, 3 * s, -3 * s, s}}};
    }
  }
  throw Error(ErrorKind::kInvalidArgument, "cubic basis: unknown basis");
}

RationalMatrix operator*(const RationalMatrix& a, const RationalMatrix& b) {
  RationalMatrix c;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      Rational sum;
      for (std::size_t k = 0; k < 4; ++k) sum = sum + a[i][k] * b[k][j];
      c[i][j] = sum;
    }
  }
  return c;
}

RationalMatrix inverse(const RationalMatrix& m) {
  RationalMatrix a = m, inv;
  for (std::size_t i = 0; i < 4; ++i) inv[i][i] = 1;
  for (std::size_t col = 0; col < 4; ++col) {
    std::size_t pivot = col;
    while (pivot < 4 && a[pivot][col] == Rational(0)) ++pivot;
    if (pivot == 4) throw Error(ErrorKind::kInvalidArgument, "cubic basis: singular matrix");
    std::swap(a[pivot], a[col]);
    std::swap(inv[pivot], inv[col]);
    const Rational p = a[col][col];
    for (std::size_t j = 0; j < 4; ++j) {
      a[col][j] = a[col][j] / p;
      inv[col][j] = inv[col][j] / p;
    }
    for (std::size_t r = 0; r < 4; ++r) {
      if (r == col || a[r][col] == Rational(0)) continue;
      const Rational f = a[r][col];
      for (std::size_t j = 0; j < 4; ++j) {
        a[r][j] = a[r][j] - f * a[col][j];
        inv[r][j] = inv[r][j] - f * inv[col][j];
      }
    }
  }
  return inv;
}

RationalMatrix to_bezier_matrix(CubicBasis basis) {
  return inverse(basis_matrix(CubicBasis::kBezier)) * basis_matrix(basis);
}

glm::dvec4 blending(CubicBasis basis, double u) {
  const RationalMatrix m = basis_matrix(basis);
  const double powers[4] = {1, u, u * u, u * u * u};
  glm::dvec4 b(0);
  for (std::size_t j = 0; j < 4; ++j) {
    for (std::size_t i = 0; i < 4; ++i) b[static_cast<int>(j)] += m[i][j].value() * powers[i];
  }
  return b;
}

glm::dvec3 evaluate_cubic(CubicBasis basis, std::span<const glm::dvec3, 4> q, double u) {
  const glm::dvec4 b = blending(basis, u);
  return b[0] * q[0] + b[1] * q[1] + b[2] * q[2] + b[3] * q[3];
}

std::array<glm::dvec3, 4> to_bezier(CubicBasis basis, std::span<const glm::dvec3, 4> q) {
  const RationalMatrix m = to_bezier_matrix(basis);
  std::array<glm::dvec3, 4> out{};
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) out[i] += m[i][j].value() * q[j];
  }
  return out;
}

}  // namespace facet::geom
