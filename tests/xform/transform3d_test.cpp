#include "facet/xform/transform3d.hpp"

#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;
using facet::testing::vectors_near;

TEST(Transform3d, AxisRotationsFollowTheRightHandRule) {
  EXPECT_TRUE(vectors_near(transform_point(rotate_z(std::numbers::pi / 2), {1, 0, 0}), {0, 1, 0},
                           testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(rotate_x(std::numbers::pi / 2), {0, 1, 0}), {0, 0, 1},
                           testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(rotate_y(std::numbers::pi / 2), {0, 0, 1}), {1, 0, 0},
                           testing::kRoundoff));
}

TEST(Transform3d, TranslateScaleShear) {
  EXPECT_TRUE(vectors_near(transform_point(translate({1, 2, 3}), {1, 1, 1}), {2, 3, 4},
                           testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_vector(translate({1, 2, 3}), {1, 1, 1}), {1, 1, 1},
                           testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(scale({2, 3, 4}, {1, 1, 1}), {1, 1, 1}), {1, 1, 1},
                           testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(transform_point(scale({2, 3, 4}), {1, 1, 1}), {2, 3, 4}, testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(transform_point(shear_z3(2, 3), {1, 1, 1}), {3, 4, 1}, testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(transform_point(shear_x3(2, 3), {1, 1, 1}), {1, 3, 4}, testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(transform_point(shear_y3(2, 3), {1, 1, 1}), {3, 1, 4}, testing::kRoundoff));
  EXPECT_TRUE(
      matrices_near(shear_y3(2, 3) * shear_y3(-2, -3), glm::dmat4(1.0), testing::kRoundoff));
}

TEST(Transform3d, ReflectionThroughPlanes) {
  // The xy plane (z = 0): z changes sign.
  EXPECT_TRUE(vectors_near(transform_point(reflect_plane({0, 0, 1}, 0), {1, 2, 3}), {1, 2, -3},
                           testing::kRoundoff));
  // The plane x + y + z = 3 (normal not unit length): the origin reflects to (2, 2, 2).
  EXPECT_TRUE(vectors_near(transform_point(reflect_plane({1, 1, 1}, 3), {0, 0, 0}), {2, 2, 2},
                           testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(reflect_origin3(), {1, -2, 3}), {-1, 2, -3},
                           testing::kRoundoff));
  EXPECT_THROW(reflect_plane({0, 0, 0}, 1), Error);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int i = 0; i < 200; ++i) {
    const glm::dmat4 m = reflect_plane({u(rng), u(rng), u(rng)}, u(rng));
    EXPECT_TRUE(matrices_near(m * m, glm::dmat4(1.0), 1e-9)) << "reflection twice";
  }
}

TEST(Transform3d, InstanceTransformScalesThenOrientsThenLocates) {
  const glm::dmat4 m =
      instance_transform({2, 1, 1}, glm::dmat3(rotate_z(std::numbers::pi / 2)), {10, 0, 0});
  // (1, 0, 0) → scaled (2, 0, 0) → turned (0, 2, 0) → placed (10, 2, 0).
  EXPECT_TRUE(vectors_near(transform_point(m, {1, 0, 0}), {10, 2, 0}, testing::kRoundoff));
  EXPECT_TRUE(
      matrices_near(m, translate({10, 0, 0}) * rotate_z(std::numbers::pi / 2) * scale({2, 1, 1}),
                    testing::kRoundoff));
}

TEST(Transform3d, RotationInverseIsItsTranspose) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < 200; ++i) {
    const glm::dmat4 r = rotate_x(u(rng)) * rotate_y(u(rng)) * rotate_z(u(rng));
    EXPECT_TRUE(matrices_near(r * glm::transpose(r), glm::dmat4(1.0), testing::kRoundoff));
  }
}

}  // namespace
}  // namespace facet::xform
