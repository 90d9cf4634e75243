#include "facet/xform/frame.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/xform/transform3d.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::matrices_near;
using facet::testing::vectors_near;

TEST(Frame, ChangeOfFrame) {
  // A frame at (1, 2, 3) whose axes are the world's turned 90° about z.
  const Frame f{{1, 2, 3}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 1}};
  EXPECT_TRUE(vectors_near(transform_point(frame_to_world(f), {1, 0, 0}), {1, 3, 3}, 1e-15));
  EXPECT_TRUE(vectors_near(transform_point(world_to_frame(f), {1, 3, 3}), {1, 0, 0}, 1e-15));
  // Vectors ignore the origin.
  EXPECT_TRUE(vectors_near(transform_vector(frame_to_world(f), {1, 0, 0}), {0, 1, 0}, 1e-15));
  const Frame g{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}};
  const glm::dmat4 fg = change_of_frame(f, g);
  EXPECT_TRUE(vectors_near(transform_point(fg, {1, 0, 0}), {0.5, 1.5, 1.5}, 1e-15));
  EXPECT_TRUE(matrices_near(change_of_frame(g, f) * fg, glm::dmat4(1.0), 1e-12));
  EXPECT_THROW(world_to_frame({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}}), Error);
}

TEST(Frame, AffineAndConvexCombinations) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {2, 0, 0}, {0, 4, 0}};
  const std::vector<double> mid = {0.5, 0.5, 0};
  EXPECT_TRUE(vectors_near(affine_combination(p, mid), {1, 0, 0}, 1e-15));
  const std::vector<double> outside = {-1, 1, 1};  // affine, not convex
  EXPECT_TRUE(vectors_near(affine_combination(p, outside), {2, 4, 0}, 1e-15));
  EXPECT_THROW(convex_combination(p, outside), Error);
  const std::vector<double> not_one = {1, 1, 0};
  EXPECT_THROW(affine_combination(p, not_one), Error);
  EXPECT_THROW(affine_combination(p, std::vector<double>{1}), Error);
}

TEST(Frame, BarycentricCoordinates) {
  const glm::dvec2 a{0, 0}, b{4, 0}, c{0, 4};
  EXPECT_TRUE(vectors_near(barycentric({1, 1}, a, b, c), {0.5, 0.25, 0.25}, 1e-15));
  EXPECT_TRUE(vectors_near(barycentric(b, a, b, c), {0, 1, 0}, 1e-15));
  EXPECT_TRUE(vectors_near(barycentric({4, 4}, a, b, c), {-1, 1, 1}, 1e-15));  // outside
  EXPECT_THROW(barycentric({1, 1}, a, b, glm::dvec2(8, 0)), Error);
  // 3D: a point above the triangle projects onto it.
  const glm::dvec3 a3{0, 0, 0}, b3{4, 0, 0}, c3{0, 4, 0};
  EXPECT_TRUE(vectors_near(barycentric(glm::dvec3(1, 1, 7), a3, b3, c3), {0.5, 0.25, 0.25}, 1e-15));
  EXPECT_THROW(barycentric(glm::dvec3(0), a3, a3, c3), Error);
}

}  // namespace
}  // namespace facet::xform
