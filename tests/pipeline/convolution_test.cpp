// Convolution through the accumulation buffer: the named kernels and rows of weights, a single
// bright pixel spread into the kernel as written (top row above), negative and above-one sums
// clamped only at the end, alpha kept, and the kernels and framebuffers it refuses.
#include "facet/pipeline/convolution.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet::pipeline {
namespace {

Framebuffer filled(int w, int h, glm::vec4 c, int samples = 1) {
  FramebufferFormat format{.colors = {ColorFormat::kRgba32F}};
  format.samples = samples;
  Framebuffer fb(w, h, format);
  fb.clear_color(c);
  return fb;
}

TEST(Convolution, NamedKernelsAndRowsOfWeights) {
  const std::optional<Kernel> box = parse_kernel("box3");
  ASSERT_TRUE(box);
  EXPECT_EQ(box->width, 3);
  EXPECT_FLOAT_EQ(box->weights[4], 1.0f / 9);
  const std::optional<Kernel> g5 = parse_kernel("gaussian5");
  ASSERT_TRUE(g5);
  EXPECT_EQ(g5->weights.size(), 25u);
  EXPECT_FLOAT_EQ(g5->weights[12], 36.0f / 256);
  EXPECT_FLOAT_EQ(g5->weights[0], 1.0f / 256);
  float sum = 0;
  const Kernel edges = *parse_kernel("edges");
  for (const float w : edges.weights) sum += w;
  EXPECT_EQ(sum, 0);
  const std::optional<Kernel> rows = parse_kernel("1, 2, 3; 4,5,6 ;7,8,-9.5");
  ASSERT_TRUE(rows);
  EXPECT_EQ(rows->height, 3);
  EXPECT_EQ(rows->weights.back(), -9.5f);
  EXPECT_TRUE(parse_kernel("2"));  // 1 × 1: a scale
  for (const char* bad : {"", "box", "1,2", "1,2,3;4,5", "1,,3", "1;2", "a,b,c", "1,2,3;",
                          "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17", "inf"})
    EXPECT_FALSE(parse_kernel(bad)) << bad;
}

TEST(Convolution, APixelSpreadsIntoTheKernelAsWritten) {
  // An asymmetric kernel: 1 lands above and left of the pixel, 9 below and right.
  Framebuffer fb = filled(7, 7, {0, 0, 0, 0.5f});
  fb.color_f32().at(3, 3) = {0.25f, 0.25f, 0.25f, 0.5f};
  convolve(*parse_kernel("1,2,3;4,5,6;7,8,9"), fb);
  const float taps[3][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};  // rows from the top (y = 4)
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 7; ++x) {
      const int c = x - 2, r = 4 - y;
      const bool in = c >= 0 && c < 3 && r >= 0 && r < 3;
      const float want = in ? std::min(0.25f * taps[r][c], 1.0f) : 0;
      EXPECT_NEAR(fb.color_f32().at(x, y).r, want, 1e-6f) << x << "," << y;
      EXPECT_EQ(fb.color_f32().at(x, y).a, 0.5f);  // alpha kept
    }
}

TEST(Convolution, SumsAreClampedOnceAtTheEnd) {
  // Sharpening a flat colour gives it back: 5·c − 4·c, though 5·c alone is above one.
  Framebuffer flat = filled(5, 5, {0.6f, 0.3f, 0.9f, 1});
  convolve(*parse_kernel("sharpen"), flat);
  const glm::vec4 c = flat.color_f32().at(2, 2);
  EXPECT_NEAR(c.r, 0.6f, 1e-6f);
  EXPECT_NEAR(c.b, 0.9f, 1e-6f);
  // Edges on flat colour: zero everywhere, edges included (they clamp to themselves).
  Framebuffer edges = filled(5, 5, {0.6f, 0.3f, 0.9f, 1});
  convolve(*parse_kernel("edges"), edges);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_NEAR(edges.color_f32().at(x, y).g, 0, 1e-6f);
}

TEST(Convolution, RefusesBadKernelsAndMultisampledFloat) {
  Framebuffer fb = filled(4, 4, {0, 0, 0, 1});
  EXPECT_THROW(convolve(Kernel{2, 1, {1, 1}}, fb), Error);
  EXPECT_THROW(convolve(Kernel{3, 3, {1, 1}}, fb), Error);
  Framebuffer multi = filled(4, 4, {0, 0, 0, 1}, 4);
  EXPECT_THROW(convolve(*parse_kernel("box3"), multi), Error);
}

}  // namespace
}  // namespace facet::pipeline
