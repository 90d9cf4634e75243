// Antialiased lines and points: the exact pixel coverage functions, coverage written into alpha
// (sums equal the shapes' areas), lines and points in multisampled framebuffers, and
// multisampled framebuffers with multisampling off.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "facet/pipeline/pixel_coverage.hpp"
#include "support/pipeline_draw.hpp"

namespace facet::pipeline {
namespace {

using testing::ColoredVertex;
using testing::draw;
using testing::pixel;

TEST(PixelCoverage, QuadAndDiscAreas) {
  EXPECT_DOUBLE_EQ(
      quad_pixel_coverage({{{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}}, 0, 0), 0.25);
  EXPECT_DOUBLE_EQ(quad_pixel_coverage({{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}}, 2, -3), 1);
  EXPECT_DOUBLE_EQ(quad_pixel_coverage({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}}, 7, 0), 0);
  // A diamond through the pixel's edge midpoints covers half of it (either winding).
  EXPECT_DOUBLE_EQ(quad_pixel_coverage({{{3.5, 2}, {3, 2.5}, {3.5, 3}, {4, 2.5}}}, 3, 2), 0.5);
  // A disc's pixel coverages add up to its area, wherever its centre lies.
  for (const glm::dvec2 centre : {glm::dvec2{0, 0}, glm::dvec2{0.3, -0.7}, glm::dvec2{5.5, 2.25}}) {
    for (double r : {0.3, 1.0, 2.75, 10.0}) {
      double sum = 0;
      for (int y = -20; y < 20; ++y) {
        for (int x = -20; x < 20; ++x) {
          const double c = disc_pixel_coverage(centre, r, x, y);
          ASSERT_GE(c, 0);
          ASSERT_LE(c, 1);
          sum += c;
        }
      }
      EXPECT_NEAR(sum, std::numbers::pi * r * r, 1e-9) << r;
    }
  }
  EXPECT_DOUBLE_EQ(disc_pixel_coverage({0, 0}, 10, 0, 0), 1);
  // A quarter of a unit disc centred on a pixel corner, inside that pixel.
  EXPECT_NEAR(disc_pixel_coverage({1, 1}, 1, 0, 0), std::numbers::pi / 4, 1e-12);
}

// Renders into a float attachment with alpha 1 and no blending, so each pixel's alpha is the
// coverage exactly; returns the alpha channel's sum.
double coverage_sum(Renderer& r, Framebuffer& fb, const std::vector<ColoredVertex>& v, Primitive p,
                    float* max_alpha = nullptr) {
  fb.clear_color({0, 0, 0, 0});
  draw(r, fb, v, p);
  double sum = 0;
  float top = 0;
  for (const glm::vec4& c : fb.color_f32().pixels()) {
    sum += c.a;
    top = std::max(top, c.a);
  }
  if (max_alpha) *max_alpha = top;
  return sum;
}

TEST(SmoothLines, CoverageAddsUpToTheRectangle) {
  Framebuffer fb(96, 96, FramebufferFormat{.colors = {ColorFormat::kRgba32F}});
  Renderer r(2);
  r.state().line_smooth = true;
  for (float width : {1.0f, 2.5f, 6.0f}) {
    r.state().line_width = width;
    for (double angle : {0.0, 0.3, 0.7853981633974483, 1.2, 2.9}) {
      const glm::dvec2 a{48 - 30 * std::cos(angle), 48 - 30 * std::sin(angle)};
      const glm::dvec2 b{48 + 30 * std::cos(angle), 48 + 30 * std::sin(angle)};
      float top = 0;
      const double sum = coverage_sum(
          r, fb, {{pixel(a.x, a.y, 96, 96), {1, 1, 1, 1}}, {pixel(b.x, b.y, 96, 96), {1, 1, 1, 1}}},
          Primitive::kLines, &top);
      // Endpoints snap to 1/256 pixel, so the length is 60 within 2/256.
      EXPECT_NEAR(sum, 60.0 * width, 0.01 * width) << width << " at " << angle;
      EXPECT_LE(top, 1.0f);
    }
  }
  // Width 1 along a row of pixel centres covers that row fully and nothing else; the ends, on
  // pixel centres, cover half of their pixels.
  r.state().line_width = 1;
  coverage_sum(
      r, fb, {{pixel(10.5, 20.5, 96, 96), {1, 1, 1, 1}}, {pixel(40.5, 20.5, 96, 96), {1, 1, 1, 1}}},
      Primitive::kLines);
  EXPECT_FLOAT_EQ(fb.color_f32()(25, 20).a, 1);
  EXPECT_FLOAT_EQ(fb.color_f32()(10, 20).a, 0.5f);
  EXPECT_FLOAT_EQ(fb.color_f32()(40, 20).a, 0.5f);
  EXPECT_FLOAT_EQ(fb.color_f32()(25, 21).a, 0);
  EXPECT_FLOAT_EQ(fb.color_f32()(25, 19).a, 0);
}

TEST(SmoothLines, BlendWithTheirCoverage) {
  Framebuffer fb(32, 32);
  fb.clear_color({0, 0, 0, 1});
  Renderer r(0);
  r.state().line_smooth = true;
  r.state().blend = {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha,
                     BlendFactor::kOne, BlendFactor::kZero};
  // Along a row of pixel edges: the two rows beside it are half covered.
  draw(r, fb, {{pixel(4, 16, 32, 32), {1, 1, 1, 1}}, {pixel(28, 16, 32, 32), {1, 1, 1, 1}}},
       Primitive::kLines);
  EXPECT_EQ(fb.color()(16, 16), (Rgba8{128, 128, 128, 128}));  // alpha: the source's
  EXPECT_EQ(fb.color()(16, 15), (Rgba8{128, 128, 128, 128}));
  EXPECT_EQ(fb.color()(16, 17), (Rgba8{0, 0, 0, 255}));
}

TEST(SmoothPoints, CoverageAddsUpToTheDisc) {
  Framebuffer fb(64, 64, FramebufferFormat{.colors = {ColorFormat::kRgba32F}});
  Renderer r(1);
  r.state().point_smooth = true;
  for (float size : {1.0f, 3.0f, 6.5f, 20.0f}) {
    r.state().point_size = size;
    float top = 0;
    const double sum =
        coverage_sum(r, fb, {{pixel(31.3, 30.8, 64, 64), {1, 1, 1, 1}}}, Primitive::kPoints, &top);
    EXPECT_NEAR(sum, std::numbers::pi * size * size / 4, 1e-4) << size;
    EXPECT_LE(top, 1.0f);
  }
  EXPECT_FLOAT_EQ(fb.color_f32()(31, 30).a, 1);  // the centre pixel of the 20-pixel disc
}

TEST(MultisampledLines, CoverSamplesInsideTheirRectangle) {
  Framebuffer fb(48, 48, 4);
  fb.clear_color({0, 0, 0, 1});
  Renderer r(1);
  // Width 1 along a row of pixel centres: the row's samples lie within ±3/8 of the centre.
  draw(r, fb,
       {{pixel(10.5, 20.5, 48, 48), {1, 1, 1, 1}}, {pixel(30.5, 20.5, 48, 48), {1, 1, 1, 1}}},
       Primitive::kLines);
  fb.resolve();
  EXPECT_EQ(fb.color()(20, 20), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(fb.color()(20, 21), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(fb.color()(20, 19), (Rgba8{0, 0, 0, 255}));
  // The segments of a straight strip share no sample (each rectangle is half-open along its
  // line): with additive blending of ½ no sample reaches 1. (Wide segments meeting at an angle
  // do overlap, in GL too.)
  fb.clear_color({0, 0, 0, 0});
  r.state().blend = {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
                     BlendFactor::kOne};
  r.state().line_width = 3;
  const glm::vec4 half{0.5f, 0.5f, 0.5f, 0.5f};
  const glm::dvec2 a{5, 7}, b{43, 39};
  std::vector<ColoredVertex> strip;
  for (double t : {0.0, 0.37, 0.5, 0.71, 1.0}) {
    const glm::dvec2 p = a + (b - a) * t;
    strip.push_back({pixel(p.x, p.y, 48, 48), half});
  }
  draw(r, fb, strip, Primitive::kLineStrip);
  int lit = 0;
  for (int s = 0; s < 4; ++s) {
    for (const Rgba8& p : fb.color_sample(s).pixels()) {
      ASSERT_LE(p.r, 128);
      lit += p.r > 0;
    }
  }
  // About width × length samples per sample plane.
  const double length = std::hypot(38, 32);
  EXPECT_NEAR(lit / 4.0, 3 * length, 0.05 * 3 * length);
}

TEST(MultisampledPoints, SquaresOrDiscs) {
  Framebuffer fb(32, 32, 8);
  Renderer r(0);
  r.state().point_size = 4;
  // A 4-pixel square on a pixel corner covers 4 × 4 pixels fully.
  fb.clear_color({0, 0, 0, 1});
  draw(r, fb, {{pixel(10, 10, 32, 32), {1, 1, 1, 1}}}, Primitive::kPoints);
  fb.resolve();
  int full = 0, partial = 0;
  for (const Rgba8& p : fb.color().pixels()) {
    full += p.r == 255;
    partial += p.r > 0 && p.r < 255;
  }
  EXPECT_EQ(full, 16);
  EXPECT_EQ(partial, 0);
  // Smooth: a disc; the covered samples approximate its area.
  r.state().point_smooth = true;
  r.state().point_size = 12;
  fb.clear_color({0, 0, 0, 1});
  draw(r, fb, {{pixel(16, 16, 32, 32), {1, 1, 1, 1}}}, Primitive::kPoints);
  int samples = 0;
  for (int s = 0; s < 8; ++s) {
    for (const Rgba8& p : fb.color_sample(s).pixels()) samples += p.r == 255;
  }
  EXPECT_NEAR(samples / 8.0, std::numbers::pi * 36, 0.04 * std::numbers::pi * 36);
}

// With multisampling off, a multisampled framebuffer's every sample holds what a single-sampled
// framebuffer's pixel holds, for triangles, lines (wide and smooth ones too) and points.
TEST(MultisamplingOff, DrawsEverySampleAsOneSampleWouldBeDrawn) {
  const std::vector<ColoredVertex> triangle = {{pixel(3.3, 2.7, 40, 40), {1, 0.5f, 0, 1}},
                                               {pixel(36.1, 9.4, 40, 40), {0, 1, 0.25f, 1}},
                                               {pixel(12.8, 37.2, 40, 40), {0.2f, 0, 1, 1}}};
  const std::vector<ColoredVertex> line = {{pixel(2.2, 30.6, 40, 40), {1, 1, 1, 1}},
                                           {pixel(37.9, 21.3, 40, 40), {1, 1, 1, 0.5f}}};
  const std::vector<ColoredVertex> points = {{pixel(20.5, 20.5, 40, 40), {1, 0, 1, 1}},
                                             {pixel(30.2, 5.7, 40, 40), {0, 1, 1, 1}}};
  for (const bool smooth : {false, true}) {
    Framebuffer single(40, 40), multi(40, 40, 4);
    Renderer r(1);
    for (Framebuffer* fb : {&single, &multi}) {
      fb->clear_color({0, 0, 0, 1});
      r.state() = RenderState{};
      r.state().multisample = false;
      r.state().line_smooth = smooth;
      r.state().line_width = 2.5f;
      r.state().point_size = 3;
      if (smooth)
        r.state().blend = {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha,
                           BlendFactor::kOne, BlendFactor::kZero};
      draw(r, *fb, triangle, Primitive::kTriangles);
      draw(r, *fb, line, Primitive::kLines);
      draw(r, *fb, points, Primitive::kPoints);
    }
    int differing = 0, lit = 0;
    for (int s = 0; s < 4; ++s)
      for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
          differing += multi.color_sample(s)(x, y) != single.color()(x, y);
          lit += single.color()(x, y) != Rgba8{0, 0, 0, 255};
        }
    EXPECT_EQ(differing, 0) << (smooth ? "smooth" : "aliased");
    EXPECT_GT(lit, 4 * 300);
  }
  // On: the same triangle's edges are the samples' average, which single sampling never gives.
  Framebuffer multi(40, 40, 4);
  multi.clear_color({0, 0, 0, 1});
  Renderer r(1);
  draw(r, multi,
       {{pixel(3.3, 2.7, 40, 40), {1, 1, 1, 1}},
        {pixel(36.1, 9.4, 40, 40), {1, 1, 1, 1}},
        {pixel(12.8, 37.2, 40, 40), {1, 1, 1, 1}}},
       Primitive::kTriangles);
  multi.resolve();
  int partial = 0;
  for (const Rgba8& p : multi.color().pixels()) partial += p.r > 0 && p.r < 255;
  EXPECT_GT(partial, 40);
}

}  // namespace
}  // namespace facet::pipeline
