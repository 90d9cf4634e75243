#include "facet/xform/inverse.hpp"

#include <random>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/xform/axis_rotation.hpp"
#include "facet/xform/transform2d.hpp"
#include "facet/xform/transform3d.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;

TEST(Inverse, ClosedFormsOfTheElementaryTransforms) {
  const glm::dmat4 id(1.0);
  EXPECT_TRUE(
      matrices_near(translate(glm::dvec3(1, 2, 3)) * translate(glm::dvec3(-1, -2, -3)), id, 1e-15));
  EXPECT_TRUE(
      matrices_near(scale(glm::dvec3(2, 4, 8)) * scale(glm::dvec3(0.5, 0.25, 0.125)), id, 1e-15));
  EXPECT_TRUE(matrices_near(rotate_x(0.3) * rotate_x(-0.3), id, 1e-15));
  EXPECT_TRUE(matrices_near(shear_z3(2, 3) * shear_z3(-2, -3), id, 1e-15));
  EXPECT_TRUE(matrices_near(inverse_by_cofactors(translate(glm::dvec3(1, 2, 3))),
                            translate(glm::dvec3(-1, -2, -3)), 1e-15));
  EXPECT_TRUE(matrices_near(inverse_by_cofactors(rotate(0.4)), rotate(-0.4), 1e-15));
}

TEST(Inverse, DeterminantsByCofactors) {
  EXPECT_DOUBLE_EQ(determinant(glm::dmat3(2.0)), 8.0);
  EXPECT_DOUBLE_EQ(determinant(glm::dmat4(2.0)), 16.0);
  // Rows (1 2 3) (0 1 4) (5 6 0): det = 1.
  const glm::dmat3 m = glm::transpose(glm::dmat3(1, 2, 3, 0, 1, 4, 5, 6, 0));
  EXPECT_DOUBLE_EQ(determinant(m), 1.0);
  const glm::dmat3 inv = inverse_by_cofactors(m);
  // The textbook inverse: rows (−24 18 5) (20 −15 −4) (−5 4 1).
  EXPECT_TRUE(
      matrices_near(inv, glm::transpose(glm::dmat3(-24, 18, 5, 20, -15, -4, -5, 4, 1)), 1e-12));
}

TEST(Inverse, RandomMatricesInvertAndAgreeWithGlm) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 500; ++i) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = u(rng);
    if (std::abs(glm::determinant(m)) < 1e-3) continue;
    EXPECT_NEAR(determinant(m), glm::determinant(m), 1e-9);
    const glm::dmat4 inv = inverse_by_cofactors(m);
    EXPECT_TRUE(matrices_near(m * inv, glm::dmat4(1.0), 1e-8));
    EXPECT_TRUE(matrices_near(inv, glm::inverse(m), 1e-8));
  }
}

TEST(Inverse, SingularMatricesAreAClearError) {
  const glm::dmat4 flat = scale(glm::dvec3(1, 1, 0));
  try {
    inverse_by_cofactors(flat);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("singular (determinant = 0)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(inverse_by_cofactors(glm::dmat3(0.0)), Error);
  EXPECT_THROW(affine_inverse(flat), Error);
  glm::dmat4 projective(1.0);
  projective[2][3] = -1;
  EXPECT_THROW(affine_inverse(projective), Error);
}

TEST(Inverse, AffineAndRigidShortcuts) {
  const glm::dmat4 affine = translate(glm::dvec3(3, -1, 2)) * rotate_y(0.8) *
                            scale(glm::dvec3(2, 3, 0.5)) * shear_x3(0.3, 0.1);
  EXPECT_TRUE(matrices_near(affine_inverse(affine) * affine, glm::dmat4(1.0), 1e-12));
  const glm::dmat4 rigid = translate(glm::dvec3(3, -1, 2)) * rotate_axis(1.1, {1, 2, 3});
  EXPECT_TRUE(matrices_near(rigid_inverse(rigid), inverse_by_cofactors(rigid), 1e-12));
}

}  // namespace
}  // namespace facet::xform
