#include "facet/xform/classical_views.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/xform/transform3d.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::vectors_near;
constexpr double kDeg = std::numbers::pi / 180;

TEST(ClassicalViews, Multiview) {
  const glm::dvec3 p{1, 2, 3};
  EXPECT_TRUE(vectors_near(transform_point(multiview(Multiview::kFront), p), {1, 2, 0}, 1e-12));
  EXPECT_TRUE(vectors_near(transform_point(multiview(Multiview::kTop), p), {1, -3, 0}, 1e-12));
  EXPECT_TRUE(vectors_near(transform_point(multiview(Multiview::kSide), p), {-3, 2, 0}, 1e-12));
}

TEST(ClassicalViews, CavalierAndCabinet) {
  // The unit z vector is drawn at full length for cavalier and half length for cabinet.
  const glm::dvec3 zc = transform_point(cavalier(30 * kDeg), {0, 0, 1});
  EXPECT_NEAR(glm::length(glm::dvec2(zc)), 1, 1e-12);
  EXPECT_NEAR(std::atan2(zc.y, zc.x), 30 * kDeg, 1e-12);
  const glm::dvec3 zb = transform_point(cabinet(45 * kDeg), {0, 0, 1});
  EXPECT_NEAR(glm::length(glm::dvec2(zb)), 0.5, 1e-12);
  // Faces parallel to the projection plane keep their true shape.
  EXPECT_TRUE(vectors_near(transform_point(cabinet(0.3), {2, 3, 0}), {2, 3, 0}, 1e-12));
  EXPECT_THROW(oblique(0, 0), Error);
  EXPECT_THROW(oblique(std::numbers::pi / 2, 0), Error);
}

TEST(ClassicalViews, AxonometricForeshortening) {
  const AxonometricAngles iso = isometric_angles();
  EXPECT_NEAR(iso.theta_y, 45 * kDeg, 1e-12);
  EXPECT_NEAR(iso.phi_x, 35.26438968 * kDeg, 1e-9);
  const double f = std::sqrt(2.0 / 3.0);
  EXPECT_TRUE(vectors_near(foreshortening(axonometric(iso.theta_y, iso.phi_x)), {f, f, f}, 1e-12));

  const AxonometricAngles di = dimetric_angles(0.5);
  const glm::dvec3 fd = foreshortening(axonometric(di.theta_y, di.phi_x));
  EXPECT_NEAR(fd.z, 0.5, 1e-12);
  EXPECT_NEAR(fd.x, fd.y, 1e-12);

  const AxonometricAngles tri = trimetric_angles(0.8, 0.9);
  const glm::dvec3 ft = foreshortening(axonometric(tri.theta_y, tri.phi_x));
  EXPECT_NEAR(ft.x, 0.8, 1e-12);
  EXPECT_NEAR(ft.y, 0.9, 1e-12);
  EXPECT_NEAR(glm::dot(ft, ft), 2, 1e-12);  // fx² + fy² + fz² = 2 for any axonometric view
  EXPECT_THROW(trimetric_angles(0.1, 0.2), Error);
  EXPECT_THROW(dimetric_angles(1.5), Error);
}

TEST(ClassicalViews, VanishingPointsOfOneTwoAndThreePointPerspective) {
  const double d = -1;
  EXPECT_EQ(principal_vanishing_points(n_point_perspective(d, 0, 0)), 1);
  EXPECT_EQ(principal_vanishing_points(n_point_perspective(d, 30 * kDeg, 0)), 2);
  EXPECT_EQ(principal_vanishing_points(n_point_perspective(d, 30 * kDeg, 20 * kDeg)), 3);
  // One-point: lines along z converge at the centre of the picture.
  const auto vz = vanishing_point(n_point_perspective(d, 0, 0), {0, 0, 1});
  ASSERT_TRUE(vz.has_value());
  EXPECT_TRUE(vectors_near(*vz, {0, 0}, 1e-12));
  EXPECT_FALSE(vanishing_point(n_point_perspective(d, 0, 0), {1, 0, 0}).has_value());
  // Two-point, turned by θ about y: x lines vanish at (d·cot θ·(−1)… computed directly.
  const double theta = 30 * kDeg;
  const auto vx = vanishing_point(n_point_perspective(d, theta, 0), {1, 0, 0});
  ASSERT_TRUE(vx.has_value());
  EXPECT_NEAR(vx->x, d * std::cos(theta) / -std::sin(theta), 1e-12);
  EXPECT_NEAR(vx->y, 0, 1e-12);
  // A far point along the direction projects close to its vanishing point.
  const glm::dvec3 far = transform_point(n_point_perspective(d, theta, 0),
                                         glm::dvec3(0, 0, -1) + 1e7 * glm::dvec3(1, 0, 0));
  EXPECT_NEAR(far.x, vx->x, 1e-6);
}

}  // namespace
}  // namespace facet::xform
