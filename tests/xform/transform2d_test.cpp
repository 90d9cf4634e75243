#include "facet/xform/transform2d.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;
using facet::testing::vectors_near;
// A handful of multiplications of numbers of order 10: agreement to 1e-12.

TEST(Transform2d, ScaledTriangleOfTheExamGuide) {
  // Scale A(4, 5), B(8, 10), C(8, 2) by 2 in x and 3 in y: (8, 15), (16, 30), (16, 6).
  const glm::dmat3 s = scale({2, 3});
  EXPECT_TRUE(vectors_near(transform_point(s, {4, 5}), {8, 15}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(s, {8, 10}), {16, 30}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(s, {8, 2}), {16, 6}, testing::kRoundoff));
}

TEST(Transform2d, MagnifyAndRotate) {
  // Triangle A(0, 0), B(1, 1), C(5, 2) magnified twice and rotated by 45°:
  // B → (0, 2√2), C → (6/√2, 14/√2) = (4.2426, 9.8995).
  const glm::dmat3 m = rotate(std::numbers::pi / 4) * scale({2, 2});
  EXPECT_TRUE(vectors_near(transform_point(m, {0, 0}), {0, 0}, testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(transform_point(m, {1, 1}), {0, 2 * std::sqrt(2.0)}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(m, {5, 2}), {4.242640687, 9.899494937}, 1e-9));
}

TEST(Transform2d, SquareRotatedAboutItsCorner) {
  // Square P(0,0), Q(0,10), R(10,10), S(10,0) rotated 45° anticlockwise about R(10, 10).
  const glm::dmat3 m = rotate(std::numbers::pi / 4, {10, 10});
  const double h = 10 / std::sqrt(2.0);
  EXPECT_TRUE(vectors_near(transform_point(m, {0, 0}), {10, 10 - 2 * h}, 1e-9));
  EXPECT_TRUE(vectors_near(transform_point(m, {0, 10}), {10 - h, 10 - h}, 1e-9));
  EXPECT_TRUE(vectors_near(transform_point(m, {10, 10}), {10, 10}, 1e-9));
  EXPECT_TRUE(vectors_near(transform_point(m, {10, 0}), {10 + h, 10 - h}, 1e-9));
  // The fixed-point form is T(p)·R·T(−p), not T(−p)·R·T(p) as one slide prints it.
  EXPECT_FALSE(matrices_near(
      m, translate({-10, -10}) * rotate(std::numbers::pi / 4) * translate({10, 10}), 1));
}

TEST(Transform2d, ComposedTranslationsAdd) {
  // T(1, −1)·T(−1, 2) = T(0, 1): the point (2, 1) goes to (1, 3) and then to (2, 2).
  const glm::dmat3 first = translate({-1, 2}), second = translate({1, -1});
  EXPECT_TRUE(vectors_near(transform_point(first, {2, 1}), {1, 3}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(second * first, {2, 1}), {2, 2}, testing::kRoundoff));
  EXPECT_TRUE(matrices_near(second * first, translate({0, 1}), testing::kRoundoff));
}

TEST(Transform2d, RotationTakingADirectionOntoTheXAxis) {
  // R = [u | v] with u = (2, 3)/√13 turns the x axis onto u; its transpose turns (2, 3) onto +x.
  const double theta = std::atan2(3.0, 2.0);
  EXPECT_TRUE(vectors_near(transform_point(rotate(-theta), {2, 3}), {std::sqrt(13.0), 0},
                           testing::kRoundoff));
  const glm::dmat3 r = rotate(theta);
  EXPECT_TRUE(
      vectors_near(glm::dvec2(r[0]), glm::dvec2(2, 3) / std::sqrt(13.0), testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(glm::dvec2(r[1]), glm::dvec2(-3, 2) / std::sqrt(13.0), testing::kRoundoff));
}

TEST(Transform2d, ScaleAboutAFixedPointKeepsIt) {
  const glm::dmat3 m = scale({3, 0.5}, {2, -1});
  EXPECT_TRUE(vectors_near(transform_point(m, {2, -1}), {2, -1}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(m, {3, 1}), {5, 0}, testing::kRoundoff));
}

TEST(Transform2d, ShearsRelativeToAReferenceLine) {
  EXPECT_TRUE(vectors_near(transform_point(shear_x(2), {1, 1}), {3, 1}, testing::kRoundoff));
  // x-shear relative to y = −1: points on that line do not move.
  EXPECT_TRUE(
      vectors_near(transform_point(shear_x(0.5, -1), {4, -1}), {4, -1}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(shear_x(0.5, -1), {0, 1}), {1, 1}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(shear_y(0.5, -1), {1, 0}), {1, 1}, testing::kRoundoff));
  EXPECT_TRUE(
      matrices_near(shear_x(0.5, 3) * shear_x(-0.5, 3), glm::dmat3(1.0), testing::kRoundoff));
}

TEST(Transform2d, Reflections) {
  EXPECT_TRUE(vectors_near(transform_point(reflect_x_axis(), {2, 3}), {2, -3}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(reflect_y_axis(), {2, 3}), {-2, 3}, testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(transform_point(reflect_origin(), {2, 3}), {-2, -3}, testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(transform_point(reflect_y_equals_x(), {2, 3}), {3, 2}, testing::kRoundoff));
  EXPECT_TRUE(vectors_near(transform_point(reflect_y_equals_minus_x(), {2, 3}), {-3, -2},
                           testing::kRoundoff));
  EXPECT_TRUE(matrices_near(reflect_line(1, 0), reflect_y_equals_x(), testing::kRoundoff));
  EXPECT_TRUE(matrices_near(reflect_line(-1, 0), reflect_y_equals_minus_x(), testing::kRoundoff));
  // y = 2x + 1: (0, 1) is on it; (2, 0) reflects to (−2, 2) (the midpoint (0, 1) is on the line
  // and the displacement (−4, 2) is perpendicular to the direction (1, 2)).
  EXPECT_TRUE(
      vectors_near(transform_point(reflect_line(2, 1), {0, 1}), {0, 1}, testing::kRoundoff));
  EXPECT_TRUE(
      vectors_near(transform_point(reflect_line(2, 1), {2, 0}), {-2, 2}, testing::kRoundoff));
  EXPECT_THROW(reflect_line(INFINITY, 0), Error);
}

TEST(Transform2d, PropertiesOnRandomInputs) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 500; ++i) {
    const double theta = u(rng);
    const glm::dmat3 r = rotate(theta, {u(rng), u(rng)});
    EXPECT_TRUE(matrices_near(rotate(theta) * rotate(-theta), glm::dmat3(1.0), testing::kRoundoff));
    EXPECT_TRUE(matrices_near(glm::transpose(rotate(theta)), rotate(-theta), testing::kRoundoff));
    const glm::dmat3 f = reflect_line(u(rng), u(rng));
    EXPECT_TRUE(matrices_near(f * f, glm::dmat3(1.0), 1e-9)) << "reflection twice";
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-9);
    EXPECT_NEAR(glm::determinant(f), -1.0, 1e-9);
  }
}

}  // namespace
}  // namespace facet::xform
