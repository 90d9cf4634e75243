#include "facet/xform/projection.hpp"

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

TEST(Projection, OrthoMapsTheBoxCornersToPlusMinusOne) {
  const double l = -3, r = 5, b = -1, t = 2, n = 1, f = 10;
  const glm::dmat4 m = ortho(l, r, b, t, n, f);
  for (double x : {l, r})
    for (double y : {b, t})
      for (double z : {-n, -f}) {
        const glm::dvec3 p = transform_point(m, {x, y, z});
        EXPECT_TRUE(vectors_near(glm::abs(p), {1, 1, 1}, 1e-12));
      }
  EXPECT_TRUE(vectors_near(transform_point(m, {l, b, -n}), {-1, -1, -1}, 1e-12));
  // The seed prints Ortho's scale as 2/(left − right); it is 2/(right − left).
  EXPECT_GT(m[0][0], 0);
  EXPECT_TRUE(matrices_near(m, glm::orthoRH_NO(l, r, b, t, n, f), 1e-15));
}

TEST(Projection, FrustumAndPerspectiveMatchGl) {
  EXPECT_TRUE(matrices_near(frustum(-1, 2, -0.5, 1.5, 0.5, 50),
                            glm::frustumRH_NO(-1.0, 2.0, -0.5, 1.5, 0.5, 50.0), 1e-15));
  const double fovy = 60 * std::numbers::pi / 180;
  EXPECT_TRUE(matrices_near(perspective(fovy, 1.5, 0.1, 100),
                            glm::perspectiveRH_NO(fovy, 1.5, 0.1, 100.0), 1e-12));
}

TEST(Projection, NearAndFarMapToMinusOneAndOneAndDepthOrderIsKept) {
  const double n = 0.5, f = 20;
  const glm::dmat4 m = perspective(1.0, 1.3, n, f);
  EXPECT_NEAR(transform_point(m, {0.1, 0.1, -n}).z, -1, 1e-12);
  EXPECT_NEAR(transform_point(m, {3, -2, -f}).z, 1, 1e-12);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> depth(n, f);
  for (int i = 0; i < 1000; ++i) {
    const double z1 = depth(rng), z2 = depth(rng);
    const double d1 = transform_point(m, {0, 0, -z1}).z, d2 = transform_point(m, {0, 0, -z2}).z;
    EXPECT_EQ(z1 < z2, d1 < d2) << z1 << " " << z2;
  }
}

TEST(Projection, SimplePerspectiveDividesByZOverD) {
  const glm::dmat4 m = simple_perspective(-2);
  EXPECT_TRUE(vectors_near(transform_point(m, {4, 6, -4}), {2, 3, -2}, 1e-15));  // d·x/z, d·y/z, d
  EXPECT_THROW(simple_perspective(0), Error);
}

TEST(Projection, ViewNormalizationComposesToTheFrustum) {
  const double l = -1, r = 3, b = -2, t = 1, n = 1, f = 9;
  const ViewNormalization v = normalize_frustum(l, r, b, t, n, f);
  EXPECT_TRUE(matrices_near(v.perspective * v.scale * v.shear, frustum(l, r, b, t, n, f), 1e-12));
  // After the shear the frustum's centre line is the −z axis; after the scale its sides are at 45°.
  const glm::dvec3 centre = transform_point(v.shear, {(l + r) / 2, (b + t) / 2, -n});
  EXPECT_TRUE(vectors_near(centre, {0, 0, -n}, 1e-12));
  const glm::dvec3 corner = transform_point(v.scale * v.shear, {r, t, -n});
  EXPECT_TRUE(vectors_near(corner, {n, n, -n}, 1e-12));
}

TEST(Projection, BadParametersAreClearErrors) {
  EXPECT_THROW(ortho(1, 1, 0, 1, 0, 1), Error);
  EXPECT_THROW(frustum(-1, 1, -1, 1, 0, 10), Error);
  EXPECT_THROW(frustum(-1, 1, -1, 1, 5, 2), Error);
  EXPECT_THROW(perspective(0, 1, 1, 10), Error);
  EXPECT_THROW(perspective(std::numbers::pi, 1, 1, 10), Error);
  EXPECT_THROW(perspective(1, -1, 1, 10), Error);
  EXPECT_THROW(ortho(0, NAN, 0, 1, 0, 1), Error);
  try {
    frustum(-1, 1, -1, 1, -1, 10);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("near = -1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace facet::xform
