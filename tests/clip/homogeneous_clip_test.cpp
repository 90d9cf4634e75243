// The 4D clipper: volume constraints, attribute interpolation, agreement with 2D Sutherland–Hodgman
// after the division, and bit-identical vertices on shared edges.
#include "facet/clip/homogeneous_clip.hpp"

#include <random>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "facet/clip/sutherland_hodgman.hpp"

namespace facet::clip {
namespace {

struct Vertex {
  glm::dvec4 position{0, 0, 0, 1};
  double attribute = 0;  // one varying
};

const auto kPosition = [](const Vertex& v) -> const glm::dvec4& { return v.position; };
const auto kLerp = [](const Vertex& a, const Vertex& b, double t) {
  return Vertex{a.position + t * (b.position - a.position),
                a.attribute + t * (b.attribute - a.attribute)};
};

using Poly = ClipPolygon<Vertex, 10>;

Poly triangle(const Vertex& a, const Vertex& b, const Vertex& c) {
  Poly p;
  p.push(a);
  p.push(b);
  p.push(c);
  return p;
}

// A linear function of the clip-space position, used as the attribute.
double f(const glm::dvec4& p) {
  return 0.5 * p.x - 2 * p.y + 3 * p.z + 0.25 * p.w;
}

TEST(HomogeneousClip, OutcodesAndPoints) {
  EXPECT_EQ(clip_outcode(glm::dvec4(0, 0, 0, 1)), 0);
  EXPECT_EQ(clip_outcode(glm::dvec4(-2, 0, 0, 1)), kClipLeft);
  EXPECT_EQ(clip_outcode(glm::dvec4(2, 2, 0, 1)), kClipRight | kClipTop);
  EXPECT_EQ(clip_outcode(glm::dvec4(0, 0, -3, 1)), kClipNear);
  EXPECT_EQ(clip_outcode(glm::dvec4(0, -5, 3, 1)), kClipFar | kClipBottom);
  EXPECT_TRUE(clip_point_visible(glm::dvec4(1, 1, 1, 1)));   // on the corner: inside
  EXPECT_FALSE(clip_point_visible(glm::dvec4(0, 0, 0, 0)));  // w = 0
  EXPECT_FALSE(clip_point_visible(glm::dvec4(0, 0, 0, -1)));
  EXPECT_TRUE(clip_point_visible(glm::dvec4(0, 0, -3, 1), kClipAllPlanes & ~kClipNear));
}

TEST(HomogeneousClip, TriangleInsideIsUntouched) {
  Poly p = triangle({{0, 0, 0, 1}, 1}, {{0.5, 0, 0, 1}, 2}, {{0, 0.5, 0.2, 1}, 3}), scratch;
  ASSERT_EQ(clip_polygon(p, scratch, kClipAllPlanes, kPosition, kLerp), 3);
  EXPECT_EQ(p.vertices[1].attribute, 2);
  Poly outside = triangle({{2, 0, 0, 1}, 0}, {{3, 0, 0, 1}, 0}, {{2, 1, 0, 1}, 0});
  EXPECT_EQ(clip_polygon(outside, scratch, kClipAllPlanes, kPosition, kLerp), 0);
}

TEST(HomogeneousClip, RandomTrianglesStayInTheVolumeWithLinearAttributes) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-3, 3), w(-1, 3);
  for (int n = 0; n < 5000; ++n) {
    Vertex v[3];
    for (Vertex& x : v) {
      x.position = {u(rng), u(rng), u(rng), w(rng)};
      x.attribute = f(x.position);
    }
    Poly p = triangle(v[0], v[1], v[2]), scratch;
    const int count = clip_polygon(p, scratch, kClipAllPlanes, kPosition, kLerp);
    ASSERT_TRUE(count == 0 || count >= 3);
    ASSERT_LE(count, 10);
    for (int i = 0; i < count; ++i) {
      const glm::dvec4& q = p.vertices[i].position;
      for (int plane = 0; plane < 7; ++plane) ASSERT_GE(plane_distance(q, plane), -1e-12);
      ASSERT_NEAR(p.vertices[i].attribute, f(q), 1e-9);
    }
  }
}

TEST(HomogeneousClip, SidePlanesAgreeWithSutherlandHodgmanAfterTheDivision) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-2, 2), w(0.5, 2);
  const std::uint8_t sides = kClipLeft | kClipRight | kClipBottom | kClipTop;
  for (int n = 0; n < 2000; ++n) {
    Vertex v[3];
    Polygon projected;
    for (Vertex& x : v) {
      x.position = {u(rng), u(rng), 0, w(rng)};
      projected.push_back(glm::dvec2(x.position) / x.position.w);
    }
    Poly p = triangle(v[0], v[1], v[2]), scratch;
    const int count = clip_polygon(p, scratch, sides, kPosition, kLerp);
    Polygon ours;
    for (int i = 0; i < count; ++i)
      ours.push_back(glm::dvec2(p.vertices[i].position) / p.vertices[i].position.w);
    const Polygon reference = sutherland_hodgman(projected, ClipWindow::make(-1, -1, 1, 1));
    ASSERT_NEAR(std::abs(signed_area(ours)), std::abs(signed_area(reference)), 1e-9)
        << "case " << n;
  }
}

TEST(HomogeneousClip, SharedEdgesGiveIdenticalVertices) {
  // Two triangles sharing the edge a–b, which crosses the right plane, listed in opposite
  // directions: the new vertex on that edge must be bit-identical in both.
  const Vertex a{{0.5, -0.5, 0, 1}, 1}, b{{3, 0.7, 0.1, 1.3}, 2};
  const Vertex c{{0, 0.8, 0, 1}, 3}, d{{0.2, -0.9, 0, 1}, 4};
  Poly first = triangle(a, b, c), second = triangle(b, a, d), scratch;
  ASSERT_GT(clip_polygon(first, scratch, kClipAllPlanes, kPosition, kLerp), 0);
  ASSERT_GT(clip_polygon(second, scratch, kClipAllPlanes, kPosition, kLerp), 0);
  auto on_right_plane = [](const Poly& p, const Vertex& from) {
    for (int i = 0; i < p.count; ++i) {
      const glm::dvec4 q = p.vertices[i].position;
      if (q.x == q.w && std::abs(q.y - from.position.y) < 1) return q;
    }
    return glm::dvec4(0);
  };
  const glm::dvec4 q1 = on_right_plane(first, a), q2 = on_right_plane(second, a);
  EXPECT_NE(q1.w, 0);
  EXPECT_EQ(q1, q2);
}

TEST(HomogeneousClip, EdgeFlagsFollowTheEdgesTheyStartOn) {
  // Edge 0 → 1 is flagged, 1 → 2 and 2 → 0 are not; the right plane cuts off vertex 1.
  Poly p, scratch;
  p.push({{0, -0.5, 0, 1}, 0}, true);
  p.push({{3, 0, 0, 1}, 0}, false);
  p.push({{0, 0.5, 0, 1}, 0}, false);
  ASSERT_EQ(clip_polygon(p, scratch, kClipAllPlanes, kPosition, kLerp), 4);
  // 0 → (on 0 → 1) keeps 0 → 1's flag; the cut along x = w has none; (on 1 → 2) → 2 keeps
  // 1 → 2's; 2 → 0 its own.
  EXPECT_EQ(p.vertices[0].position.x, 0);
  EXPECT_TRUE(p.edge[0]);
  EXPECT_EQ(p.vertices[1].position.x, 1);
  EXPECT_FALSE(p.edge[1]);
  EXPECT_EQ(p.vertices[2].position.x, 1);
  EXPECT_FALSE(p.edge[2]);
  EXPECT_FALSE(p.edge[3]);
  // The same with 1 → 2 flagged instead: what is left of it keeps the flag.
  Poly q;
  q.push({{0, -0.5, 0, 1}, 0}, false);
  q.push({{3, 0, 0, 1}, 0}, true);
  q.push({{0, 0.5, 0, 1}, 0}, false);
  ASSERT_EQ(clip_polygon(q, scratch, kClipAllPlanes, kPosition, kLerp), 4);
  EXPECT_FALSE(q.edge[0]);
  EXPECT_FALSE(q.edge[1]);
  EXPECT_TRUE(q.edge[2]);
  EXPECT_FALSE(q.edge[3]);
}

TEST(HomogeneousClip, Lines) {
  Vertex a{{-2, 0, 0, 1}, f({-2, 0, 0, 1})}, b{{2, 0, 0, 1}, f({2, 0, 0, 1})};
  ASSERT_TRUE(clip_line(a, b, kClipAllPlanes, kPosition, kLerp));
  EXPECT_EQ(a.position.x, -1);
  EXPECT_EQ(b.position.x, 1);
  EXPECT_NEAR(a.attribute, f(a.position), 1e-12);
  Vertex c{{2, 0, 0, 1}, 0}, d{{3, 0, 0, 1}, 0};
  EXPECT_FALSE(clip_line(c, d, kClipAllPlanes, kPosition, kLerp));
  // Through the eye: the part behind it (w < ε) goes.
  Vertex e{{0, 0, 0, -1}, 0}, g{{0, 0, 0, 1}, 0};
  ASSERT_TRUE(clip_line(e, g, kClipAllPlanes & ~kClipNear, kPosition, kLerp));
  EXPECT_GE(e.position.w, kMinClipW * 0.999);
}

}  // namespace
}  // namespace facet::clip
