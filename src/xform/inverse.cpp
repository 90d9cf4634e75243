// Inverses by cofactors and the affine and rigid shortcuts.
#include "facet/xform/inverse.hpp"

#include <algorithm>
#include <cmath>

#include <glm/matrix.hpp>

#include "facet/core/error.hpp"
#include "facet/core/trace.hpp"

namespace facet::xform {
namespace {

// Element (row, col) of the 3×3 minor of m that leaves out row r and column c.
double minor3(const glm::dmat4& m, int r, int c) {
  double e[3][3];
  for (int i = 0, ri = 0; i < 4; ++i) {
    if (i == r) continue;
    for (int j = 0, cj = 0; j < 4; ++j) {
      if (j == c) continue;
      e[ri][cj++] = m[j][i];
    }
    ++ri;
  }
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
         e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

double minor2(const glm::dmat3& m, int r, int c) {
  double e[2][2];
  for (int i = 0, ri = 0; i < 3; ++i) {
    if (i == r) continue;
    for (int j = 0, cj = 0; j < 3; ++j) {
      if (j == c) continue;
      e[ri][cj++] = m[j][i];
    }
    ++ri;
  }
  return e[0][0] * e[1][1] - e[0][1] * e[1][0];
}

template <typename Mat>
double largest_element(const Mat& m, int n) {
  double s = 0;
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) s = std::max(s, std::abs(m[c][r]));
  return s;
}

void check_invertible(double det, double scale, int n) {
  if (!std::isfinite(det) || std::abs(det) <= 1e-12 * std::pow(scale, n) || scale == 0) {
    throw Error(
        ErrorKind::kInvalidArgument,
        str_cat("matrix is singular (determinant = ", format_number(det), "), it has no inverse"));
  }
}

}  // namespace

double determinant(const glm::dmat3& m) noexcept {
  return m[0][0] * minor2(m, 0, 0) - m[1][0] * minor2(m, 0, 1) + m[2][0] * minor2(m, 0, 2);
}

double determinant(const glm::dmat4& m) noexcept {
  double det = 0;
  for (int c = 0; c < 4; ++c) det += (c % 2 ? -1 : 1) * m[c][0] * minor3(m, 0, c);
  return det;
}

glm::dmat3 inverse_by_cofactors(const glm::dmat3& m) {
  const double det = determinant(m);
  check_invertible(det, largest_element(m, 3), 3);
  glm::dmat3 inv;
  // inverse = adjugate / det, and the adjugate is the transposed cofactor matrix:
  // inv(row i, col j) = cofactor(j, i) / det.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) inv[j][i] = ((i + j) % 2 ? -1 : 1) * minor2(m, j, i) / det;
  return inv;
}

glm::dmat4 inverse_by_cofactors(const glm::dmat4& m) {
  const double det = determinant(m);
  check_invertible(det, largest_element(m, 4), 4);
  glm::dmat4 inv;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) inv[j][i] = ((i + j) % 2 ? -1 : 1) * minor3(m, j, i) / det;
  return inv;
}

glm::dmat4 affine_inverse(const glm::dmat4& m) {
  if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1) {
    throw Error(ErrorKind::kInvalidArgument,
                "affine_inverse: the last row must be (0, 0, 0, 1); use inverse_by_cofactors");
  }
  const glm::dmat3 a_inv = inverse_by_cofactors(glm::dmat3(m));
  const glm::dvec3 t = -(a_inv * glm::dvec3(m[3]));
  glm::dmat4 inv(a_inv);
  inv[3] = glm::dvec4(t, 1);
  return inv;
}

glm::dmat4 rigid_inverse(const glm::dmat4& m) noexcept {
  const glm::dmat3 rt = glm::transpose(glm::dmat3(m));
  glm::dmat4 inv(rt);
  inv[3] = glm::dvec4(-(rt * glm::dvec3(m[3])), 1);
  return inv;
}

}  // namespace facet::xform
