// Coarse depth culling: a block's bound is its largest stored depth, a triangle's floor is below
// every depth the rasterizer stores for it there (float rounding, polygon offset and D24
// included), and the lanes skip what the two rule out. The images it gives equal the
// reference's: lane_raster_test draws every depth function through it.
#include "facet/pipeline/depth_bounds.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "facet/pipeline/color_shader.hpp"
#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/triangle_raster.hpp"
#include "support/isa_limit.hpp"

namespace facet::pipeline {
namespace {

TEST(DepthBounds, KeepTheLargestDepthOfEachBlock) {
  Framebuffer fb(100, 70, FramebufferFormat{});
  DepthImage& depth = fb.depth();
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 100; ++x) depth.at(x, y) = 0.001f * static_cast<float>(x + y);
  depth.at(70, 9) = NAN;  // passes no LESS test: left out
  // The tile at (64, 0), cut by the target at x = 100 and y = 70.
  const PixelRect owned{64, 0, 100, 64};
  DepthBounds bounds(owned);
  const float* d = fb.planes().depth[0];
  EXPECT_EQ(bounds.block(64, 0), 0);
  EXPECT_EQ(bounds.block(99, 63), 4 + 7 * 8);
  EXPECT_EQ(bounds.block_x(4 + 7 * 8), 96);
  EXPECT_EQ(bounds.block_y(4 + 7 * 8), 56);
  EXPECT_EQ(bounds.bound(0, d, 100), 0.001f * (71 + 7));
  EXPECT_EQ(bounds.bound(8, d, 100), 0.001f * (71 + 15));  // x 64..71, y 8..15, NaN left out
  EXPECT_EQ(bounds.bound(4 + 7 * 8, d, 100), 0.001f * (99 + 63));  // four columns owned

  // Known bounds stay until a primitive says it wrote there.
  depth.at(64, 0) = 5;
  EXPECT_EQ(bounds.bound(0, d, 100), 0.001f * (71 + 7));
  bounds.wrote(0);
  EXPECT_EQ(bounds.bound(0, d, 100), 0.001f * (71 + 7));  // until the primitive ends
  bounds.end_primitive();
  EXPECT_EQ(bounds.bound(0, d, 100), 5.0f);
  depth.at(64, 8) = 6;
  bounds.invalidate();
  EXPECT_EQ(bounds.bound(8, d, 100), 6.0f);
}

// wrote(rect) marks exactly the blocks the rectangle reaches: after the primitive ends, those
// recompute their bounds from the depths and the others keep what they knew.
TEST(DepthBounds, AWrittenRectangleMarksTheBlocksItReaches) {
  Framebuffer fb(192, 128, FramebufferFormat{});
  DepthImage& depth = fb.depth();
  const float* d = fb.planes().depth[0];
  const PixelRect owned{64, 64, 128, 128};
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pick(0, 63);
  for (int trial = 0; trial < 200; ++trial) {
    int x0 = 64 + pick(rng), x1 = 64 + pick(rng), y0 = 64 + pick(rng), y1 = 64 + pick(rng);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const PixelRect r{x0, y0, x1 + 1, y1 + 1};
    depth.fill(1.0f);
    DepthBounds bounds(owned);
    for (int b = 0; b < 64; ++b) ASSERT_EQ(bounds.bound(b, d, 192), 1.0f);
    depth.fill(0.5f);
    bounds.wrote(r);
    bounds.end_primitive();
    for (int b = 0; b < 64; ++b) {
      const int bx = bounds.block_x(b), by = bounds.block_y(b);
      const bool reached = bx < r.x1 && bx + 8 > r.x0 && by < r.y1 && by + 8 > r.y0;
      ASSERT_EQ(bounds.bound(b, d, 192), reached ? 0.5f : 1.0f)
          << "block " << b << ", rect " << r.x0 << "," << r.y0 << " to " << r.x1 << "," << r.y1;
    }
  }
}

// A triangle through window-space corners, depths given per vertex.
TriangleSetup<4> triangle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::vec3 z, float offset,
                          const PixelRect& clip) {
  WindowVertex<4> w[3];
  const glm::dvec2 p[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    w[k].x = p[k].x;
    w[k].y = p[k].y;
    w[k].z = z[k];
    w[k].varyings = {1, 1, 1, 1};
  }
  TriangleSetup<4> t;
  if (!setup_triangle(w[0], w[1], w[2], 0, VaryingLayout<4>{}, true, clip, t)) t.bounds = {};
  t.depth_offset = offset;
  return t;
}

TEST(TriangleDepthFloor, LiesBelowEveryStoredDepthOfTheBlock) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const PixelRect clip{0, 0, 128, 128};
  long checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const double size = i % 3 == 0 ? 0.5 + 3 * u(rng) : 4 + 60 * u(rng);
    const glm::dvec2 o{128 * u(rng), 128 * u(rng)};
    const auto corner = [&] { return o + size * glm::dvec2(u(rng) - 0.5, u(rng) - 0.5); };
    // Steep and shallow slopes, depths near 0 and 1 and beyond (D24 clamps), some offsets.
    const float base = static_cast<float>(1.4 * u(rng) - 0.2);
    const float spread = static_cast<float>(i % 4 == 0 ? 0.0 : std::pow(10.0, -6 * u(rng)));
    const glm::vec3 z{base, base + spread * static_cast<float>(u(rng) - 0.5),
                      base + spread * static_cast<float>(u(rng) - 0.5)};
    const float offset = i % 5 == 0 ? static_cast<float>(1e-4 * (u(rng) - 0.5)) : 0.0f;
    const TriangleSetup<4> t = triangle(corner(), corner(), corner(), z, offset, clip);
    const bool d24 = i % 2 == 0;
    const TriangleDepthFloor<4> floor_of(t, d24);
    for (int y = t.bounds.y0; y < t.bounds.y1; ++y) {
      for (int x = t.bounds.x0; x < t.bounds.x1; ++x) {
        const std::int64_t px = x * kSubpixel + kSubpixel / 2, py = y * kSubpixel + kSubpixel / 2;
        bool covered = true;
        for (int k = 0; k < 3; ++k) covered &= t.a[k] * px + t.b[k] * py + t.c[k] + t.bias[k] >= 0;
        if (!covered) continue;
        // The lanes' depth, as the scalar rasterizer computes it.
        const glm::vec2 l = barycentrics_at(t, x, y);
        const float stored = store_depth(d24, t.z.at(l.x, l.y) + t.depth_offset);
        const int bx = x - x % 8, by = y - y % 8;
        ASSERT_GE(stored, floor_of.below(bx, by))
            << "triangle " << i << " pixel " << x << ", " << y;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50000);
}

TEST(TriangleDepthFloor, IsTightForAFlatTriangle) {
  const TriangleSetup<4> t =
      triangle({0, 0}, {64, 0}, {0, 64}, glm::vec3(0.5f), 0, PixelRect{0, 0, 64, 64});
  const TriangleDepthFloor<4> floor_of(t, false);
  EXPECT_LE(floor_of.below(8, 8), 0.5);
  EXPECT_GT(floor_of.below(8, 8), 0.5 - 2e-6);  // the margin: 2⁻¹⁹ of the terms, and 2⁻²³
  EXPECT_TRUE(floor_of.culls<CompareFunc::kLess>(8, 8, 0.4999f));
  EXPECT_TRUE(floor_of.culls<CompareFunc::kLessEqual>(8, 8, 0.4999f));
  EXPECT_FALSE(floor_of.culls<CompareFunc::kLessEqual>(8, 8, 0.5f));
  EXPECT_FALSE(floor_of.culls<CompareFunc::kLess>(8, 8, 0.5001f));
}

// The lanes consult the bounds: with bounds left stale on purpose (depths changed behind their
// back), the triangle they rule out is not drawn; with fresh ones, or none, it is.
TEST(DepthBounds, TheLanesSkipTheBlocksTheyRuleOut) {
  const PixelRect tile{0, 0, 64, 64};
  const TriangleSetup<4> t = triangle({0, 0}, {64, 0}, {0, 64}, glm::vec3(0.5f), 0, tile);
  RenderState state;
  state.depth_test = true;
  state.depth_func = CompareFunc::kLess;
  for (simd::Isa isa : {simd::Isa::kSse, simd::Isa::kAvx2, simd::Isa::kAvx512}) {
    const testing::ScopedIsaLimit limit(isa);
    Framebuffer fb(64, 64, FramebufferFormat{});
    VaryingColorShader<4> shader;
    fb.clear_depth(0.25f);
    DepthBounds stale(tile);
    rasterize_triangle(t, tile, state, fb, shader, false, &stale);  // nothing passes
    fb.clear_depth(1);
    fb.clear_color({0, 0, 0, 0});
    rasterize_triangle(t, tile, state, fb, shader, false, &stale);
    EXPECT_EQ(fb.color().at(5, 5), (Rgba8{0, 0, 0, 0})) << "culled by the stale bounds";
    DepthBounds fresh(tile);
    rasterize_triangle(t, tile, state, fb, shader, false, &fresh);
    EXPECT_EQ(fb.depth().at(5, 5), 0.5f);
    // LEQUAL at the stored depth passes: the margin never culls an equal depth.
    state.depth_func = CompareFunc::kLessEqual;
    fb.clear_color({0, 0, 0, 0});
    rasterize_triangle(t, tile, state, fb, shader, false, &fresh);
    EXPECT_NE(fb.color().at(5, 5), (Rgba8{0, 0, 0, 0}));
    state.depth_func = CompareFunc::kLess;
  }
}

}  // namespace
}  // namespace facet::pipeline
