// GoogleTest checks for glm matrices and vectors that print both operands on failure.
#pragma once

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

namespace facet::testing {

// The tolerance of results that are exact but for the rounding of a few double operations on
// values near 1.
inline constexpr double kRoundoff = 1e-12;

template <int C, int R>
std::string to_string(const glm::mat<C, R, double>& m) {
  std::ostringstream out;
  for (int r = 0; r < R; ++r) {
    out << "\n  [";
    for (int c = 0; c < C; ++c) out << (c ? ", " : "") << m[c][r];
    out << "]";
  }
  return out.str();
}

template <int N>
std::string to_string(const glm::vec<N, double>& v) {
  std::ostringstream out;
  out << "(";
  for (int i = 0; i < N; ++i) out << (i ? ", " : "") << v[i];
  return out.str() + ")";
}

template <int C, int R>
::testing::AssertionResult matrices_near(const glm::mat<C, R, double>& a,
                                         const glm::mat<C, R, double>& b, double eps) {
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r)
      if (!(std::abs(a[c][r] - b[c][r]) <= eps)) {
        return ::testing::AssertionFailure()
               << "element (row " << r << ", col " << c << ") differs by more than " << eps << ":"
               << to_string(a) << "\nvs" << to_string(b);
      }
  return ::testing::AssertionSuccess();
}

template <int N>
::testing::AssertionResult vectors_near(const glm::vec<N, double>& a, const glm::vec<N, double>& b,
                                        double eps) {
  for (int i = 0; i < N; ++i)
    if (!(std::abs(a[i] - b[i]) <= eps)) {
      return ::testing::AssertionFailure()
             << to_string(a) << " vs " << to_string(b) << " differ by more than " << eps;
    }
  return ::testing::AssertionSuccess();
}

// EXPECT_NEAR on each component of a three-component vector.
inline void expect_near3(const glm::dvec3& got, const glm::dvec3& want, double eps) {
  EXPECT_NEAR(got.x, want.x, eps) << "component 0";
  EXPECT_NEAR(got.y, want.y, eps) << "component 1";
  EXPECT_NEAR(got.z, want.z, eps) << "component 2";
}

}  // namespace facet::testing
