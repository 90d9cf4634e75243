#include "facet/xform/quaternion.hpp"

#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "facet/core/error.hpp"
#include "facet/xform/axis_rotation.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;
using facet::testing::vectors_near;

TEST(Quaternion, ProductFollowsHamilton) {
  const Quaternion i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(i * i, (Quaternion{-1, 0, 0, 0}));
  EXPECT_EQ(j * i, (Quaternion{0, 0, 0, -1}));  // not commutative
  EXPECT_THROW(normalize({0, 0, 0, 0}), Error);
  EXPECT_THROW(inverse({0, 0, 0, 0}), Error);
}

TEST(Quaternion, AgreesWithRodriguesAndGlm) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 500; ++n) {
    const glm::dvec3 axis{u(rng), u(rng), u(rng)};
    const double angle = 3 * u(rng);
    const Quaternion q = from_axis_angle(axis, angle);
    EXPECT_NEAR(norm(q), 1, 1e-12);
    EXPECT_TRUE(matrices_near(to_matrix3(q), rodrigues(angle, axis), 1e-12));
    const glm::dquat g = glm::angleAxis(angle, glm::normalize(axis));
    EXPECT_TRUE(matrices_near(to_matrix3(q), glm::mat3_cast(g), 1e-12));
    // Back from the matrix: the same rotation (q or −q).
    const Quaternion back = from_matrix(to_matrix3(q));
    EXPECT_NEAR(std::abs(dot(back, q)), 1, 1e-9);
    const glm::dvec3 v{u(rng), u(rng), u(rng)};
    EXPECT_TRUE(vectors_near(rotate(q, v), rodrigues(angle, axis) * v, 1e-12));
    EXPECT_TRUE(vectors_near(rotate(inverse(q) * q, v), v, 1e-12));
  }
}

TEST(Quaternion, FromMatrixHandlesEveryBranch) {
  // Rotations by π about each axis make a different diagonal element the largest.
  for (const glm::dvec3& axis : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1),
                                 glm::dvec3(1, 1, 0), glm::dvec3(0, 0, 0.001)}) {
    for (double angle : {0.0, 1.0, std::numbers::pi, 3.0}) {
      const glm::dmat3 r = rodrigues(angle, axis);
      EXPECT_TRUE(matrices_near(to_matrix3(from_matrix(r)), r, 1e-12));
    }
  }
}

TEST(Quaternion, SlerpStaysOnTheSphereAtConstantSpeed) {
  const Quaternion a = from_axis_angle({0, 0, 1}, 0), b = from_axis_angle({0, 0, 1}, 2.0);
  for (int i = 0; i <= 10; ++i) {
    const double t = i / 10.0;
    const Quaternion s = slerp(a, b, t);
    EXPECT_NEAR(norm(s), 1, 1e-12);
    EXPECT_NEAR(std::abs(dot(s, from_axis_angle({0, 0, 1}, 2.0 * t))), 1, 1e-12);
  }
  // The shorter arc: from 0 to 350° about z goes the −10° way.
  const Quaternion mid = slerp(a, from_axis_angle({0, 0, 1}, 350 * std::numbers::pi / 180), 0.5);
  EXPECT_NEAR(std::abs(dot(mid, from_axis_angle({0, 0, 1}, -5 * std::numbers::pi / 180))), 1,
              1e-12);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 200; ++n) {
    const Quaternion p{u(rng), u(rng), u(rng), u(rng)}, q{u(rng), u(rng), u(rng), u(rng)};
    EXPECT_NEAR(norm(slerp(p, q, (u(rng) + 1) / 2)), 1, 1e-12);
  }
}

}  // namespace
}  // namespace facet::xform
