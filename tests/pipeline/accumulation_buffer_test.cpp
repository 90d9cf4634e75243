// The accumulation buffer: each glAccum operation's known answer, the scissor and colour mask,
// and convolution by shifted passes.
#include "facet/pipeline/accumulation_buffer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet::pipeline {
namespace {

Framebuffer filled(int w, int h, glm::vec4 c, ColorFormat format = ColorFormat::kRgba32F) {
  Framebuffer fb(w, h, FramebufferFormat{.colors = {format}});
  fb.clear_color(c);
  return fb;
}

void expect_near(const glm::dvec4& a, const glm::dvec4& b, double tolerance = 1e-6) {
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[k], b[k], tolerance) << "channel " << k;
}

TEST(AccumulationBuffer, EachOperation) {
  AccumulationBuffer acc(4, 3);
  Framebuffer fb = filled(4, 3, {0.5f, 0.25f, 1, 1});
  acc.clear({0.1, 0.2, 0.3, 0.4});
  expect_near(acc.at(3, 2), {0.1, 0.2, 0.3, 0.4});
  acc.apply(AccumOp::kAccum, 0.5f, fb);  // + ½C
  expect_near(acc.at(0, 0), {0.35, 0.325, 0.8, 0.9});
  acc.apply(AccumOp::kLoad, 2, fb);  // = 2C
  expect_near(acc.at(1, 1), {1, 0.5, 2, 2});
  acc.apply(AccumOp::kAdd, -0.25f, fb);
  expect_near(acc.at(2, 1), {0.75, 0.25, 1.75, 1.75});
  acc.apply(AccumOp::kMult, 0.5f, fb);
  expect_near(acc.at(2, 2), {0.375, 0.125, 0.875, 0.875});
  acc.apply(AccumOp::kReturn, 2, fb);  // 2A, clamped to [0, 1]
  EXPECT_EQ(fb.color_f32().at(3, 0), glm::vec4(0.75f, 0.25f, 1, 1));
}

// A 16-bit buffer keeps each term truncated to a multiple of 1/32767 (as Mesa's does).
TEST(AccumulationBuffer, FixedPointTruncatesEachTerm) {
  AccumulationBuffer acc(1, 1, 16);
  Framebuffer fb = filled(1, 1, {0.5f, 1, 0.1f, 0});
  acc.clear({0, 0, 0, 0});
  acc.apply(AccumOp::kAccum, 1.0f / 3, fb);
  const double q = 32767;
  expect_near(
      acc.at(0, 0),
      {std::trunc(0.5 / 3 * q) / q, std::trunc(1.0 / 3 * q) / q, std::trunc(0.1f / 3.0 * q) / q, 0},
      1e-9);
  acc.apply(AccumOp::kAccum, 1.0f / 3, fb);
  EXPECT_NEAR(acc.at(0, 0).y, 2 * std::trunc(1.0 / 3 * q) / q, 1e-9);
  acc.apply(AccumOp::kMult, 0.5f, fb);
  EXPECT_NEAR(acc.at(0, 0).y, std::trunc(1.0 / 3 * q) / q, 1e-9);  // kept values stay kept
  EXPECT_THROW(AccumulationBuffer(1, 1, 1), Error);
}

TEST(AccumulationBuffer, ReturnHonoursTheMaskAndEveryOpTheScissor) {
  AccumulationBuffer acc(4, 4);
  Framebuffer fb = filled(4, 4, {1, 1, 1, 1}, ColorFormat::kRgba8);
  RenderState state;
  state.scissor = ScissorRect{1, 1, 2, 2};
  acc.apply(AccumOp::kLoad, 0.5f, fb, state);
  expect_near(acc.at(0, 0), {0, 0, 0, 0});
  expect_near(acc.at(1, 2), {0.5, 0.5, 0.5, 0.5});
  state.color_mask = {true, false, true, false};
  acc.apply(AccumOp::kReturn, 1, fb, state);
  EXPECT_EQ(fb.color().at(1, 1), (Rgba8{128, 255, 128, 255}));
  EXPECT_EQ(fb.color().at(0, 0), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(fb.color().at(3, 3), (Rgba8{255, 255, 255, 255}));
  acc.clear({1, 1, 1, 1}, ScissorRect{0, 0, 1, 1});
  expect_near(acc.at(0, 0), {1, 1, 1, 1});
  expect_near(acc.at(1, 0), {0, 0, 0, 0});
}

TEST(AccumulationBuffer, AveragingManyPassesLosesNothing) {
  // 255 passes of 1/255 each of a value an 8-bit buffer holds exactly: the sum returns it.
  AccumulationBuffer acc(2, 2);
  Framebuffer fb = filled(2, 2, {3 / 255.0f, 0, 1, 1}, ColorFormat::kRgba8);
  for (int i = 0; i < 255; ++i) acc.apply(AccumOp::kAccum, 1 / 255.0f, fb);
  Framebuffer out = filled(2, 2, {0, 0, 0, 0}, ColorFormat::kRgba8);
  acc.apply(AccumOp::kReturn, 1, out);
  EXPECT_EQ(out.color().at(1, 1), (Rgba8{3, 0, 255, 255}));
}

TEST(AccumulationBuffer, ConvolutionByShiftedPassesReproducesTheKernel) {
  // One white pixel on black, convolved with a 3×3 kernel: the kernel, centred on the pixel.
  Framebuffer fb = filled(7, 7, {0, 0, 0, 0});
  fb.color_f32().at(3, 3) = {1, 1, 1, 1};
  const float kernel[3][3] = {{1, 2, 1}, {2, 4, 2}, {1, 2, 1}};
  AccumulationBuffer acc(7, 7);
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) acc.accumulate_shifted(fb, i, j, kernel[j + 1][i + 1] / 16);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 7; ++x) {
      const int i = x - 3, j = y - 3;
      const double want = std::abs(i) <= 1 && std::abs(j) <= 1 ? kernel[j + 1][i + 1] / 16.0 : 0;
      EXPECT_NEAR(acc.at(x, y).r, want, 1e-7) << x << "," << y;
    }
  // A constant image stays constant (edges clamp).
  Framebuffer grey = filled(7, 7, {0.5f, 0.5f, 0.5f, 1});
  AccumulationBuffer blur(7, 7);
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) blur.accumulate_shifted(grey, i, j, 1.0f / 9);
  expect_near(blur.at(0, 6), {0.5, 0.5, 0.5, 1});
}

TEST(AccumulationBuffer, RefusesAnotherSize) {
  AccumulationBuffer acc(4, 4);
  Framebuffer fb = filled(4, 5, {0, 0, 0, 0});
  EXPECT_THROW(acc.apply(AccumOp::kAccum, 1, fb), Error);
  EXPECT_THROW(acc.accumulate_shifted(fb, 0, 0, 1), Error);
  EXPECT_THROW(AccumulationBuffer(0, 4), Error);
}

}  // namespace
}  // namespace facet::pipeline
