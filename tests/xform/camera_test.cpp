#include "facet/xform/camera.hpp"

#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/xform/transform3d.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;
using facet::testing::vectors_near;

TEST(Camera, LookAtMatchesGluLookAt) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 eye{u(rng), u(rng), u(rng)}, at{u(rng), u(rng), u(rng)},
        up{u(rng), u(rng), u(rng)};
    EXPECT_TRUE(matrices_near(look_at(eye, at, up), glm::lookAtRH(eye, at, up), 1e-9));
    // The eye goes to the origin and `at` onto the −z axis.
    EXPECT_TRUE(vectors_near(transform_point(look_at(eye, at, up), eye), {0, 0, 0}, 1e-9));
    const glm::dvec3 a = transform_point(look_at(eye, at, up), at);
    EXPECT_NEAR(a.x, 0, 1e-9);
    EXPECT_NEAR(a.y, 0, 1e-9);
    EXPECT_LT(a.z, 0);
  }
}

TEST(Camera, DegenerateUpOrDirectionIsAClearError) {
  try {
    look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("parallel to the line of sight"), std::string::npos);
  }
  EXPECT_THROW(look_at({1, 1, 1}, {1, 1, 1}, {0, 1, 0}), Error);
  EXPECT_THROW(look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 0}), Error);
  EXPECT_THROW(view_matrix({0, 0, 0}, {0, 0, 0}, {0, 1, 0}), Error);
}

TEST(Camera, VrpVpnVupBasis) {
  Trace trace;
  const ViewBasis b = view_basis({0, 0, 2}, {0, 3, 0}, &trace);
  EXPECT_TRUE(vectors_near(b.n, {0, 0, 1}, 1e-15));
  EXPECT_TRUE(vectors_near(b.u, {1, 0, 0}, 1e-15));
  EXPECT_TRUE(vectors_near(b.v, {0, 1, 0}, 1e-15));
  EXPECT_EQ(trace.steps().size(), 3u);
  // A tilted up vector is projected: v stays perpendicular to n.
  const ViewBasis t = view_basis({1, 0, 1}, {0, 1, 1});
  EXPECT_NEAR(glm::dot(t.v, t.n), 0, 1e-15);
  EXPECT_NEAR(glm::dot(t.u, t.n), 0, 1e-15);
  EXPECT_TRUE(matrices_near(view_matrix({1, 2, 3}, {0, 0, 1}, {0, 1, 0}),
                            translate(glm::dvec3(-1, -2, -3)), 1e-15));
}

TEST(Camera, YawPitchRoll) {
  EXPECT_TRUE(matrices_near(yaw_pitch_roll_view({1, 2, 3}, 0, 0, 0),
                            translate(glm::dvec3(-1, -2, -3)), 1e-15));
  // Yaw 90°: the camera turns left to look down −x, so a point at −x is straight ahead.
  const glm::dvec3 p =
      transform_point(yaw_pitch_roll_view({0, 0, 0}, std::numbers::pi / 2, 0, 0), {-5, 0, 0});
  EXPECT_TRUE(vectors_near(p, {0, 0, -5}, 1e-12));
  // Pitch up 90°: looking at +y.
  const glm::dvec3 q =
      transform_point(yaw_pitch_roll_view({0, 0, 0}, 0, std::numbers::pi / 2, 0), {0, 5, 0});
  EXPECT_TRUE(vectors_near(q, {0, 0, -5}, 1e-12));
}

TEST(Camera, AzimuthElevationTwistAgreesWithLookAt) {
  const glm::dvec3 at{1, 2, 3};
  const double d = 10, az = 0.6, el = 0.4;
  const glm::dvec3 eye =
      at + d * glm::dvec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  EXPECT_TRUE(matrices_near(azimuth_elevation_twist_view(at, d, az, el, 0),
                            look_at(eye, at, {0, 1, 0}), 1e-12));
  // Twist turns the picture about the line of sight.
  const glm::dmat4 twisted = azimuth_elevation_twist_view(at, d, az, el, std::numbers::pi / 2);
  EXPECT_TRUE(
      matrices_near(twisted, rotate_z(-std::numbers::pi / 2) * look_at(eye, at, {0, 1, 0}), 1e-12));
  EXPECT_THROW(azimuth_elevation_twist_view(at, 0, 0, 0, 0), Error);
}

}  // namespace
}  // namespace facet::xform
