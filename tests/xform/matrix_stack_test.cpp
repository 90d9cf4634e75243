#include "facet/xform/matrix_stack.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/xform/axis_rotation.hpp"
#include "facet/xform/transform3d.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;
using facet::testing::vectors_near;

TEST(MatrixStack, PostMultipliesLikeGl) {
  MatrixStack s;
  s.translate({1, 0, 0});
  s.rotate(90, {0, 0, 1});
  // glTranslate then glRotate: vertices are rotated first, then translated.
  EXPECT_TRUE(vectors_near(transform_point(s.top(), {1, 0, 0}), {1, 1, 0}, 1e-12));
  s.load_identity();
  s.scale({2, 2, 2});
  s.multiply(translate(glm::dvec3(1, 0, 0)));
  EXPECT_TRUE(vectors_near(transform_point(s.top(), {0, 0, 0}), {2, 0, 0}, 1e-12));
}

TEST(MatrixStack, PushAndPopIsolateChanges) {
  MatrixStack s(3);
  s.translate({0, 1, 0});
  s.push();
  s.rotate(45, {1, 0, 0});
  EXPECT_EQ(s.depth(), 2);
  s.pop();
  EXPECT_TRUE(matrices_near(s.top(), translate(glm::dvec3(0, 1, 0)), 0));
  s.push();
  s.push();
  EXPECT_THROW(s.push(), Error);  // depth 3 is the limit
  s.pop();
  s.pop();
  EXPECT_THROW(s.pop(), Error);
  EXPECT_THROW(MatrixStack(0), Error);
  s.load(scale(glm::dvec3(3)));
  EXPECT_EQ(s.top()[0][0], 3);
}

TEST(MatrixStack, TransformStateHasGlsStacks) {
  TransformState state;
  EXPECT_EQ(state.mode(), MatrixMode::kModelView);
  EXPECT_EQ(state.stack(MatrixMode::kModelView).max_depth(), 32);
  EXPECT_EQ(state.stack(MatrixMode::kProjection).max_depth(), 2);
  state.set_mode(MatrixMode::kProjection);
  state.current().scale({2, 2, 2});
  EXPECT_EQ(state.stack(MatrixMode::kProjection).top()[0][0], 2);
  EXPECT_EQ(state.stack(MatrixMode::kModelView).top()[0][0], 1);
}

}  // namespace
}  // namespace facet::xform
