#include "facet/xform/shadow.hpp"

#include <random>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/xform/transform3d.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;
using facet::testing::vectors_near;

TEST(Shadow, AngelsShadowOnTheGround) {
  // Light at (xl, yl, zl) over the plane y = 0: Angel's M = T(l)·P·T(−l) with P(3,1) = −1/yl.
  const glm::dvec3 l{1, 4, 2};
  glm::dmat4 p(1.0);
  p[1][3] = -1 / l.y;
  p[3][3] = 0;
  const glm::dmat4 angel = translate(l) * p * translate(-l);
  const glm::dmat4 m = projected_shadow({0, 1, 0, 0}, {l, 1});
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 100; ++i) {
    const glm::dvec3 q{u(rng), u(rng) * 0.5 + 1.5, u(rng)};
    EXPECT_TRUE(vectors_near(transform_point(m, q), transform_point(angel, q), 1e-9));
    const glm::dvec3 s = transform_point(m, q);
    EXPECT_NEAR(s.y, 0, 1e-12);  // on the plane
    // Light, point and shadow are collinear.
    EXPECT_NEAR(glm::length(glm::cross(q - l, s - l)), 0, 1e-9);
  }
}

TEST(Shadow, DirectionalLightAndErrors) {
  // Sun straight overhead: the shadow is the orthographic footprint.
  const glm::dmat4 m = projected_shadow({0, 1, 0, 0}, {0, 1, 0, 0});
  EXPECT_TRUE(vectors_near(transform_point(m, {2, 5, 3}), {2, 0, 3}, 1e-12));
  EXPECT_THROW(projected_shadow({0, 1, 0, 0}, {1, 0, 1, 1}), Error);  // light on the plane
}

}  // namespace
}  // namespace facet::xform
