// Lines, points and the polygon modes through the renderer.
#include "facet/pipeline/line_raster.hpp"

#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/image_compare.hpp"
#include "facet/pipeline/renderer.hpp"

namespace facet::pipeline {
namespace {

struct V {
  glm::vec3 p;  // window coordinates
};

// Draws `v` as `primitive` in window coordinates, counting hits in the red channel.
struct Scene {
  int w, h;
  Framebuffer fb;
  Renderer r;
  glm::mat4 ortho;
  Scene(int width, int height, int threads = 0)
      : w(width),
        h(height),
        fb(width, height),
        r(threads),
        ortho(glm::ortho(0.0f, float(width), 0.0f, float(height), -1.0f, 1.0f)) {
    fb.clear_color({0, 0, 0, 0});
    r.state().blend = {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
                       BlendFactor::kOne};
  }
  void draw(const std::vector<V>& v, Primitive primitive,
            std::span<const std::uint8_t> edge_flags = {}) {
    DrawCall<V> call;
    call.vertices = v;
    call.primitive = primitive;
    call.edge_flags = edge_flags;
    r.draw(
        fb, call,
        [this](const V& in) {
          ShadedVertex<0> out;
          out.position = ortho * glm::vec4(in.p, 1);
          return out;
        },
        [](const Fragment<0>&, glm::vec4& c) {
          c = {1.0f / 255, 0, 0, 0};
          return true;
        });
  }
  int hits(int x, int y) const { return fb.color()(x, y).r; }
  int total() const {
    int n = 0;
    for (const Rgba8& p : fb.color().pixels()) n += p.r;
    return n;
  }
};

TEST(Lines, HalfOpenAlongTheMajorAxis) {
  Scene s(16, 8);
  s.draw({{{2.5f, 3.5f, 0}}, {{10.5f, 3.5f, 0}}}, Primitive::kLines);
  for (int x = 0; x < 16; ++x) EXPECT_EQ(s.hits(x, 3), x >= 2 && x < 10 ? 1 : 0) << x;
  EXPECT_EQ(s.total(), 8);
  Scene d(12, 12);
  d.draw({{{0.5f, 0.5f, 0}}, {{8.5f, 8.5f, 0}}}, Primitive::kLines);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(d.hits(i, i), 1) << i;
  EXPECT_EQ(d.total(), 8);
}

// Consecutive segments along the same major axis share their vertex's pixel column once. (Where
// a strip turns from x-major to y-major the corner pixel may be drawn by both, as in GL.)
TEST(Lines, StripsDrawSharedVerticesOnce) {
  Scene s(64, 32);
  s.draw({{{2.2f, 3.1f, 0}}, {{20.7f, 9.4f, 0}}, {{35.3f, 2.8f, 0}}, {{60.6f, 22.2f, 0}}},
         Primitive::kLineStrip);
  for (const Rgba8& p : s.fb.color().pixels()) ASSERT_LE(p.r, 1);
  EXPECT_EQ(s.total(), 59);  // columns 2 … 60 (centres in [2.2, 60.6)), each once
  Scene loop(32, 32);
  loop.draw({{{2.2f, 3.1f, 0}}, {{20.7f, 9.4f, 0}}, {{25.3f, 28.8f, 0}}, {{4.6f, 22.2f, 0}}},
            Primitive::kLineLoop);
  for (const Rgba8& p : loop.fb.color().pixels()) ASSERT_LE(p.r, 2);
}

TEST(Lines, EitherDirectionSameInterior) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(1, 63);
  for (int trial = 0; trial < 50; ++trial) {
    const V a{{u(rng), u(rng), 0}}, b{{u(rng), u(rng), 0}};
    Scene ab(64, 64), ba(64, 64);
    ab.draw({a, b}, Primitive::kLines);
    ba.draw({b, a}, Primitive::kLines);
    // They may differ only in the pixels at the two ends.
    EXPECT_LE(compare(ab.fb.color(), ba.fb.color()).differing_pixels, 2) << trial;
  }
}

TEST(Lines, WideLinesExtendInTheMinorDirection) {
  Scene s(16, 16);
  s.r.state().line_width = 3;
  s.draw({{{2.5f, 8.5f, 0}}, {{12.5f, 8.5f, 0}}}, Primitive::kLines);
  for (int y = 0; y < 16; ++y) EXPECT_EQ(s.hits(5, y), y >= 7 && y <= 9 ? 1 : 0) << y;
  EXPECT_EQ(s.total(), 30);
}

TEST(Lines, ClippedAtTheViewVolume) {
  Scene s(16, 16);
  s.draw({{{4.5f, 4.5f, 0}}, {{400.5f, 4.5f, 0}}}, Primitive::kLines);
  EXPECT_EQ(s.total(), 12);  // columns 4 … 15
  Scene z(16, 16);
  z.draw({{{2.5f, 4.5f, 0}}, {{12.5f, 4.5f, 3}}}, Primitive::kLines);  // leaves through far
  EXPECT_GT(z.total(), 0);
  EXPECT_LT(z.total(), 10);
}

TEST(Points, SquaresAboutTheVertexWithPointCoordinates) {
  Scene s(16, 16);
  s.draw({{{4.5f, 4.5f, 0}}}, Primitive::kPoints);
  EXPECT_EQ(s.hits(4, 4), 1);
  EXPECT_EQ(s.total(), 1);
  Scene big(16, 16);
  big.r.state().point_size = 4;
  big.draw({{{8, 8, 0}}}, Primitive::kPoints);
  for (int y = 6; y < 10; ++y)
    for (int x = 6; x < 10; ++x) EXPECT_EQ(big.hits(x, y), 1);
  EXPECT_EQ(big.total(), 16);
  // gl_PointCoord: (0, 0) at the top left.
  Framebuffer fb(16, 16);
  Renderer r(0);
  r.state().point_size = 4;
  glm::vec2 top_left{-1}, bottom_right{-1};
  DrawCall<V> call;
  const std::vector<V> one = {{{8, 8, 0}}};
  call.vertices = one;
  call.primitive = Primitive::kPoints;
  const glm::mat4 ortho = glm::ortho(0.0f, 16.0f, 0.0f, 16.0f, -1.0f, 1.0f);
  r.draw(
      fb, call,
      [&](const V& in) {
        ShadedVertex<0> out;
        out.position = ortho * glm::vec4(in.p, 1);
        return out;
      },
      [&](const Fragment<0>& f, glm::vec4& c) {
        if (f.frag_coord.x == 6.5f && f.frag_coord.y == 9.5f) top_left = f.point_coord;
        if (f.frag_coord.x == 9.5f && f.frag_coord.y == 6.5f) bottom_right = f.point_coord;
        c = glm::vec4(1);
        return true;
      });
  EXPECT_FLOAT_EQ(top_left.x, 0.125f);
  EXPECT_FLOAT_EQ(top_left.y, 0.125f);
  EXPECT_FLOAT_EQ(bottom_right.x, 0.875f);
  EXPECT_FLOAT_EQ(bottom_right.y, 0.875f);
}

// A point sprite keeps its size (GL 2.0 §3.3): 3.4 pixels about x = 10 covers the centres in
// (8.3, 11.7], four columns, where a point of the same size rounded to 3 covers three; its
// point coordinates run across the unrounded square.
TEST(Points, SpritesKeepTheirSizeUnrounded) {
  for (const bool sprite : {false, true}) {
    Scene s(20, 20);
    s.r.state().point_size = 3.4f;
    s.r.state().point_sprite = sprite;
    s.draw({{{10, 10, 0}}}, Primitive::kPoints);
    EXPECT_EQ(s.total(), sprite ? 16 : 9) << sprite;
    EXPECT_EQ(s.hits(8, 8), sprite ? 1 : 0) << sprite;
    EXPECT_EQ(s.hits(11, 11), 1) << sprite;
  }
  Framebuffer fb(20, 20);
  Renderer r(0);
  r.state().point_size = 3.4f;
  r.state().point_sprite = true;
  glm::vec2 left{-1};
  DrawCall<V> call;
  const std::vector<V> one = {{{10, 10, 0}}};
  call.vertices = one;
  call.primitive = Primitive::kPoints;
  const glm::mat4 ortho = glm::ortho(0.0f, 20.0f, 0.0f, 20.0f, -1.0f, 1.0f);
  r.draw(
      fb, call,
      [&](const V& in) {
        ShadedVertex<0> out;
        out.position = ortho * glm::vec4(in.p, 1);
        return out;
      },
      [&](const Fragment<0>& f, glm::vec4& c) {
        if (f.frag_coord.x == 8.5f && f.frag_coord.y == 10.5f) left = f.point_coord;
        c = glm::vec4(1);
        return true;
      });
  EXPECT_FLOAT_EQ(left.x, 0.5f + (8.5f - 10.0f) / 3.4f);
  EXPECT_FLOAT_EQ(left.y, 0.5f - (10.5f - 10.0f) / 3.4f);
}

TEST(PolygonMode, LinesAndPointsOfTriangles) {
  const std::vector<V> tri = {{{2.5f, 2.5f, 0}}, {{28.5f, 2.5f, 0}}, {{2.5f, 28.5f, 0}}};
  Scene fill(32, 32), line(32, 32), point(32, 32);
  fill.draw(tri, Primitive::kTriangles);
  line.r.state().polygon_mode = PolygonMode::kLine;
  line.draw(tri, Primitive::kTriangles);
  point.r.state().polygon_mode = PolygonMode::kPoint;
  point.draw(tri, Primitive::kTriangles);
  EXPECT_EQ(point.total(), 3);
  EXPECT_EQ(line.hits(10, 10), 0);  // no interior
  EXPECT_EQ(line.hits(10, 2), 1);   // the bottom edge
  EXPECT_LT(line.total(), fill.total() / 4);
  // Culling applies before the polygon mode.
  Scene culled(32, 32);
  culled.r.state().polygon_mode = PolygonMode::kLine;
  culled.r.state().cull = CullMode::kFront;
  culled.draw(tri, Primitive::kTriangles);
  EXPECT_EQ(culled.total(), 0);
}

TEST(PolygonMode, QuadsAndPolygonsShowTheirOutlineNotTheirDiagonals) {
  const std::vector<V> quad = {
      {{2.5f, 2.5f, 0}}, {{28.5f, 2.5f, 0}}, {{28.5f, 28.5f, 0}}, {{2.5f, 28.5f, 0}}};
  Scene line(32, 32), point(32, 32);
  line.r.state().polygon_mode = PolygonMode::kLine;
  line.draw(quad, Primitive::kQuads);
  for (int i = 5; i < 26; ++i) {
    EXPECT_EQ(line.hits(i, i), 0) << i;  // neither diagonal
    EXPECT_EQ(line.hits(i, 31 - i), 0) << i;
    EXPECT_EQ(line.hits(i, 2), 1) << i;  // the bottom edge, once
    EXPECT_EQ(line.hits(2, i), 1) << i;  // the left edge
  }
  // Point mode draws each vertex once, though two triangles share two of them.
  point.r.state().polygon_mode = PolygonMode::kPoint;
  point.draw(quad, Primitive::kQuads);
  EXPECT_EQ(point.total(), 4);
  // GL's edge flags: an edge is drawn when the vertex starting it is flagged; filling ignores
  // them.
  const std::uint8_t flags[4] = {1, 0, 1, 0};  // the bottom and top edges
  Scene flagged(32, 32), filled(32, 32), plain(32, 32);
  flagged.r.state().polygon_mode = PolygonMode::kLine;
  flagged.draw(quad, Primitive::kQuads, flags);
  for (int i = 5; i < 26; ++i) {
    EXPECT_EQ(flagged.hits(i, 2), 1) << i;
    EXPECT_EQ(flagged.hits(i, 28), 1) << i;
    EXPECT_EQ(flagged.hits(2, i), 0) << i;
    EXPECT_EQ(flagged.hits(28, i), 0) << i;
  }
  filled.draw(quad, Primitive::kQuads, flags);
  plain.draw(quad, Primitive::kQuads);
  EXPECT_EQ(filled.total(), plain.total());
  Scene pentagon(32, 32);
  pentagon.r.state().polygon_mode = PolygonMode::kPoint;
  pentagon.draw({{{4.5f, 4.5f, 0}},
                 {{26.5f, 4.5f, 0}},
                 {{28.5f, 18.5f, 0}},
                 {{15.5f, 28.5f, 0}},
                 {{2.5f, 18.5f, 0}}},
                Primitive::kPolygon);
  EXPECT_EQ(pentagon.total(), 5);
  Scene strip(32, 32);
  strip.r.state().polygon_mode = PolygonMode::kLine;
  strip.draw({{{2.5f, 2.5f, 0}},
              {{2.5f, 28.5f, 0}},
              {{15.5f, 2.5f, 0}},
              {{15.5f, 28.5f, 0}},
              {{28.5f, 2.5f, 0}},
              {{28.5f, 28.5f, 0}}},
             Primitive::kQuadStrip);
  EXPECT_EQ(strip.hits(9, 9), 0);
  EXPECT_EQ(strip.hits(15, 15), 2);  // the shared edge, once by each quad
}

TEST(PolygonMode, EdgesMadeByClippingAreNotDrawn) {
  // A quad whose right half lies beyond the view volume's z = −w plane (in.p.z > 1 here): its
  // outline stops at the cut, and the cut itself is no edge.
  Scene s(32, 32);
  s.r.state().polygon_mode = PolygonMode::kLine;
  s.draw({{{2.5f, 2.5f, 0}}, {{28.5f, 2.5f, 2}}, {{28.5f, 28.5f, 2}}, {{2.5f, 28.5f, 0}}},
         Primitive::kQuads);
  EXPECT_EQ(s.hits(8, 2), 1);                                      // bottom edge, left part
  EXPECT_EQ(s.hits(24, 2), 0);                                     // bottom edge, clipped part
  EXPECT_EQ(s.hits(2, 15), 1);                                     // left edge
  for (int x = 12; x < 20; ++x) EXPECT_EQ(s.hits(x, 15), 0) << x;  // no cut, no diagonal
}

TEST(PolygonMode, OffsetMovesFilledDepth) {
  Framebuffer fb(8, 8);
  fb.clear_depth(1);
  Renderer r(0);
  r.state().depth_test = true;
  r.state().polygon_offset = {0, 4, true, false, false};
  const std::vector<V> quad = {{{-1, -1, 0}}, {{1, -1, 0}}, {{1, 1, 0}},
                               {{-1, -1, 0}}, {{1, 1, 0}},  {{-1, 1, 0}}};
  DrawCall<V> call;
  call.vertices = quad;
  r.draw(
      fb, call,
      [](const V& in) {
        ShadedVertex<0> out;
        out.position = {in.p, 1};
        return out;
      },
      [](const Fragment<0>&, glm::vec4& c) {
        c = glm::vec4(1);
        return true;
      });
  EXPECT_FLOAT_EQ(fb.depth()(3, 3), 0.5f + 4 * 0x1p-24f);
}

TEST(Lines, TiledAndReferenceIdentical) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-20, 220);
  std::vector<V> v;
  for (int i = 0; i < 600; ++i) v.push_back({{u(rng), u(rng), 0}});
  auto render = [&](int threads, bool reference, Primitive p, float width) {
    Scene s(200, 150, threads);
    s.r.set_reference(reference);
    s.r.state().line_width = width;
    s.r.state().point_size = width;
    s.draw(v, p);
    return ImageRgba8(s.fb.color());
  };
  for (Primitive p : {Primitive::kLines, Primitive::kLineStrip, Primitive::kPoints}) {
    const ImageRgba8 ref = render(0, true, p, 3);
    for (int threads : {0, 3}) EXPECT_TRUE(compare(render(threads, false, p, 3), ref).identical());
  }
}

}  // namespace
}  // namespace facet::pipeline
