#include "facet/xform/euler.hpp"

#include <array>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "facet/xform/axis_rotation.hpp"
#include "facet/xform/transform3d.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;

TEST(Euler, OrdersComposeInTheOrderWritten) {
  const glm::dvec3 a{0.3, -0.7, 1.1};
  EXPECT_TRUE(matrices_near(euler_to_matrix(EulerOrder::kXYZ, a),
                            glm::dmat3(rotate_x(a.x) * rotate_y(a.y) * rotate_z(a.z)), 1e-12));
  EXPECT_TRUE(matrices_near(euler_to_matrix(EulerOrder::kZXZ, a),
                            glm::dmat3(rotate_z(a.x) * rotate_x(a.y) * rotate_z(a.z)), 1e-12));
  EXPECT_EQ(parse_euler_order("zyx"), EulerOrder::kZYX);
  EXPECT_EQ(parse_euler_order("XYQ"), std::nullopt);
  EXPECT_EQ(all_euler_orders().size(), 12u);
}

TEST(Euler, DecompositionRoundTripsForEveryOrder) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  for (EulerOrder order : all_euler_orders()) {
    for (int n = 0; n < 300; ++n) {
      const glm::dmat3 r = euler_to_matrix(order, {u(rng), u(rng), u(rng)});
      const glm::dvec3 angles = matrix_to_euler(order, r);
      ASSERT_TRUE(matrices_near(euler_to_matrix(order, angles), r, 1e-9))
          << to_string(order) << " case " << n;
    }
    // Gimbal lock: the middle angle at its limit.
    const std::string_view name = to_string(order);
    const bool proper = name[0] == name[2];
    const std::array<double, 2> limits =
        proper ? std::array<double, 2>{0.0, std::numbers::pi}
               : std::array<double, 2>{std::numbers::pi / 2, -std::numbers::pi / 2};
    for (double b : limits) {
      const glm::dmat3 r = euler_to_matrix(order, {0.4, b, -1.2});
      ASSERT_TRUE(matrices_near(euler_to_matrix(order, matrix_to_euler(order, r)), r, 1e-9))
          << to_string(order) << " at gimbal lock";
    }
  }
}

TEST(Euler, IncrementalRotationConverges) {
  // n increments of ω/n approach the exact rotation by |ω| about ω as n grows, with
  // orthonormalization keeping the result a rotation.
  const glm::dvec3 omega{0.2, -0.5, 0.9};
  const glm::dmat3 exact = rodrigues(glm::length(omega), omega);
  double previous_error = 1e9;
  for (int n : {10, 100, 1000}) {
    glm::dmat3 m(1.0);
    for (int i = 0; i < n; ++i) m = orthonormalize(incremental_rotation(omega / double(n)) * m);
    double error = 0;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) error = std::max(error, std::abs(m[c][r] - exact[c][r]));
    EXPECT_LT(error, previous_error);
    previous_error = error;
    EXPECT_TRUE(matrices_near(m * glm::transpose(m), glm::dmat3(1.0), 1e-12));
  }
  EXPECT_LT(previous_error, 2e-3);
}

}  // namespace
}  // namespace facet::xform
