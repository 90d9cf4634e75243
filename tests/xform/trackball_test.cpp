#include "facet/xform/trackball.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "support/matrix_near.hpp"

namespace facet::xform {
namespace {

using facet::testing::vectors_near;

TEST(Trackball, WindowCoordinatesWithYFromTheTop) {
  EXPECT_TRUE(vectors_near(window_to_trackball(50, 50, 100, 100), {0, 0}, 1e-15));
  EXPECT_TRUE(vectors_near(window_to_trackball(100, 0, 100, 100), {1, 1}, 1e-15));  // top right
  EXPECT_TRUE(vectors_near(window_to_trackball(0, 100, 100, 100), {-1, -1}, 1e-15));
  EXPECT_THROW(window_to_trackball(0, 0, 0, 10), Error);
}

TEST(Trackball, PointsLieOnTheSphere) {
  EXPECT_TRUE(vectors_near(trackball_point({0, 0}), {0, 0, 1}, 1e-15));
  EXPECT_TRUE(vectors_near(trackball_point({0.6, 0}), {0.6, 0, 0.8}, 1e-15));
  EXPECT_TRUE(vectors_near(trackball_point({3, 4}), {0.6, 0.8, 0}, 1e-15));  // outside: the rim
}

TEST(Trackball, DragRotatesThePointUnderTheCursor) {
  const glm::dvec2 from{0, 0}, to{0.6, 0};
  const Quaternion q = trackball_rotation(from, to);
  EXPECT_TRUE(vectors_near(rotate(q, trackball_point(from)), trackball_point(to), 1e-12));
  EXPECT_GT(q.y, 0);  // dragging right turns about +y
  EXPECT_EQ(trackball_rotation(to, to), Quaternion{});
}

}  // namespace
}  // namespace facet::xform
