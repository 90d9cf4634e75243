#include "facet/xform/axis_rotation.hpp"

#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/xform/transform3d.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;
using facet::testing::vectors_near;

TEST(AxisRotation, CoordinateAxesGiveTheElementaryRotations) {
  const double t = 0.7;
  EXPECT_TRUE(matrices_near(rotate_axis_composed(t, {0, 0, 0}, {0, 0, 1}), rotate_z(t), 1e-12));
  EXPECT_TRUE(matrices_near(rotate_axis_composed(t, {0, 0, 0}, {1, 0, 0}), rotate_x(t), 1e-12));
  EXPECT_TRUE(matrices_near(rotate_axis_composed(t, {0, 0, 0}, {0, 2, 0}), rotate_y(t), 1e-12));
  EXPECT_TRUE(matrices_near(rotate_axis(t, {0, 0, 5}), rotate_z(t), 1e-12));
}

TEST(AxisRotation, TheThreeDerivationsAgreeAndFixTheAxis) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 p1{u(rng), u(rng), u(rng)}, p2{u(rng), u(rng), u(rng)};
    const double theta = u(rng);
    const glm::dmat4 composed = rotate_axis_composed(theta, p1, p2);
    const glm::dmat4 basis = rotate_axis_basis(theta, p1, p2);
    const glm::dmat4 rod = translate(p1) * rotate_axis(theta, p2 - p1) * translate(-p1);
    ASSERT_TRUE(matrices_near(composed, basis, 1e-9)) << "case " << i;
    ASSERT_TRUE(matrices_near(composed, rod, 1e-9)) << "case " << i;
    // Points on the axis stay put; the rotation keeps lengths.
    const glm::dvec3 on_axis = p1 + 0.3 * (p2 - p1);
    ASSERT_TRUE(vectors_near(transform_point(composed, on_axis), on_axis, 1e-9));
    ASSERT_NEAR(glm::determinant(glm::dmat3(composed)), 1.0, 1e-9);
  }
}

TEST(AxisRotation, PositiveAngleIsCounterClockwiseSeenFromP2) {
  // Axis from the origin up the z axis: seen from above, +90° takes x to y.
  const glm::dmat4 m = rotate_axis_composed(std::numbers::pi / 2, {0, 0, 0}, {0, 0, 3});
  EXPECT_TRUE(vectors_near(transform_point(m, {1, 0, 0}), {0, 1, 0}, 1e-12));
}

TEST(AxisRotation, TraceShowsTheDerivation) {
  Trace trace;
  rotate_axis_composed(0.5, {1, 2, 3}, {1, 2, 5}, &trace);
  ASSERT_GE(trace.steps().size(), 4u);
  EXPECT_EQ(trace.steps()[0].label, "axis");
  EXPECT_EQ(trace.steps()[0].values[2].value, 1.0);  // c: the axis is along +z
}

TEST(AxisRotation, DegenerateAxesAreErrors) {
  EXPECT_THROW(rotate_axis_composed(1, {1, 1, 1}, {1, 1, 1}), Error);
  EXPECT_THROW(rotate_axis_basis(1, {1, 1, 1}, {1, 1, 1}), Error);
  EXPECT_THROW(rodrigues(1, {0, 0, 0}), Error);
  EXPECT_THROW(rodrigues(1, {NAN, 0, 0}), Error);
}

}  // namespace
}  // namespace facet::xform
