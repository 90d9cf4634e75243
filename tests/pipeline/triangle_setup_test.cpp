// Triangle setup's arithmetic: the floor division of the pixel box, the range of window
// coordinates it represents, and the depth slopes.
#include "facet/pipeline/triangle_setup.hpp"

#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

namespace facet::pipeline {
namespace {

TEST(FloorDiv, RoundsTowardNegativeInfinity) {
  EXPECT_EQ(floor_div(7, 256), 0);
  EXPECT_EQ(floor_div(-1, 256), -1);
  EXPECT_EQ(floor_div(-256, 256), -1);
  EXPECT_EQ(floor_div(-257, 256), -2);
  EXPECT_EQ(floor_div(512, 256), 2);
}

WindowVertex<0> at(double x, double y, float z = 0) {
  WindowVertex<0> v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}

constexpr PixelRect kAnywhere{-(1 << 30), -(1 << 30), 1 << 30, 1 << 30};

// Which edges own the pixel centres on them: with the top-left rule (y up) a horizontal edge
// through pixel centres belongs to the triangle below it, with the bottom-left rule to the one
// above; left edges belong to the triangle right of them either way.
TEST(SetupTriangle, TieRulesGiveEachSharedCentreToOneTriangle) {
  // A square of two triangles split along y = 2.5 (pixel centres' row 2) horizontally: below
  // (0,0)-(4,0)-(4,2.5)-(0,2.5), above (0,2.5)-(4,2.5)-(4,5)-(0,5), as two triangle pairs.
  const auto covers = [](const TriangleSetup<0>& t, int x, int y) {
    const std::int64_t px = x * kSubpixel + kSubpixel / 2, py = y * kSubpixel + kSubpixel / 2;
    for (int k = 0; k < 3; ++k)
      if (t.a[k] * px + t.b[k] * py + t.c[k] + t.bias[k] < 0) return false;
    return true;
  };
  for (const TieRule rule : {TieRule::kTopLeft, TieRule::kBottomLeft}) {
    TriangleSetup<0> below, above;
    ASSERT_TRUE(
        setup_triangle(at(0, 0), at(4, 2.5), at(0, 2.5), 0, {}, true, kAnywhere, below, rule));
    ASSERT_TRUE(
        setup_triangle(at(0, 2.5), at(4, 2.5), at(0, 5), 0, {}, true, kAnywhere, above, rule));
    const bool to_below = rule == TieRule::kTopLeft;
    EXPECT_EQ(covers(below, 1, 2), to_below);
    EXPECT_EQ(covers(above, 1, 2), !to_below);
    // The left edge x = 0 holds no centre; one at x = 0.5 through both: the left edge owns it.
    TriangleSetup<0> left;
    ASSERT_TRUE(
        setup_triangle(at(0.5, 0), at(3, 0), at(0.5, 4), 0, {}, true, kAnywhere, left, rule));
    EXPECT_TRUE(covers(left, 0, 1));
  }
}

TEST(SetupTriangle, RepresentsCoordinatesUpToTheLimitExactly) {
  // A triangle spanning nearly the whole range: its edge coefficients need 31 bits.
  const double far = kMaxWindowCoordinate - 1;
  TriangleSetup<0> t;
  ASSERT_TRUE(
      setup_triangle(at(-far, -far), at(far, -far), at(-far, far), 0, {}, true, kAnywhere, t));
  // Edge 0 runs from vertex 1 to vertex 2: a = −dy, b = dx, in 1/256 pixel.
  EXPECT_EQ(t.a[0], -static_cast<std::int64_t>(2 * far * kSubpixel));
  EXPECT_EQ(t.b[0], -static_cast<std::int64_t>(2 * far * kSubpixel));
  // The centre of pixel (−1000, −1000) is inside, so each edge is positive there, and vertex 0
  // lies on edges 1 and 2.
  const std::int64_t p = -1000 * kSubpixel + kSubpixel / 2;
  for (int k = 0; k < 3; ++k) EXPECT_GT(t.a[k] * p + t.b[k] * p + t.c[k], 0) << k;
  const std::int64_t x0 = static_cast<std::int64_t>(-far * kSubpixel);
  EXPECT_EQ(t.a[1] * x0 + t.b[1] * x0 + t.c[1], 0);
  EXPECT_EQ(t.a[2] * x0 + t.b[2] * x0 + t.c[2], 0);
}

TEST(SetupTriangle, RejectsVerticesBeyondTheLimitOrNotFinite) {
  TriangleSetup<0> t;
  for (const double x : {kMaxWindowCoordinate, -kMaxWindowCoordinate, 1e300,
                         std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_FALSE(setup_triangle(at(0, 0), at(10, 0), at(x, 10), 0, {}, true, kAnywhere, t)) << x;
    EXPECT_FALSE(setup_triangle(at(0, 0), at(10, 0), at(0, x), 0, {}, true, kAnywhere, t)) << x;
  }
  EXPECT_TRUE(setup_triangle(at(0, 0), at(10, 0), at(0, 10), 0, {}, true, kAnywhere, t));
}

TEST(DepthSlopes, AreTheDepthPlanesGradient) {
  // z = 0.25 + 0.01·x − 0.02·y over window coordinates.
  const auto z = [](double x, double y) { return static_cast<float>(0.25 + 0.01 * x - 0.02 * y); };
  TriangleSetup<0> t;
  ASSERT_TRUE(setup_triangle(at(2, 3, z(2, 3)), at(30, 5, z(30, 5)), at(7, 20, z(7, 20)), 0, {},
                             true, kAnywhere, t));
  const glm::vec2 slopes = depth_slopes(t);
  EXPECT_NEAR(slopes.x, 0.01f, 1e-6f);
  EXPECT_NEAR(slopes.y, -0.02f, 1e-6f);
}

}  // namespace
}  // namespace facet::pipeline
