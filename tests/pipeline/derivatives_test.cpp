// Screen-space derivatives of varyings (dFdx, dFdy) from 2×2 quads, for triangles under
// perspective and for lines.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "support/pipeline_draw.hpp"

namespace facet::pipeline {
namespace {

struct V {
  glm::vec3 p;
  float s;
};

// Renders varying s into attachment 0 and (ddx, ddy) of it into attachment 1, both float.
Framebuffer render_derivatives(const std::vector<V>& v, const glm::mat4& mvp, Primitive p) {
  Framebuffer fb(64, 64,
                 FramebufferFormat{.colors = {ColorFormat::kRgba32F, ColorFormat::kRgba32F}});
  fb.clear_color({-1, -1, -1, 0});
  Renderer r(2);
  DrawCall<V> call;
  call.vertices = v;
  call.primitive = p;
  VaryingLayout<1> layout;
  layout.derivatives = true;
  r.draw(
      fb, call,
      [&](const V& in) {
        ShadedVertex<1> out;
        out.position = mvp * glm::vec4(in.p, 1);
        out.varyings = {in.s};
        return out;
      },
      [](const Fragment<1>& f, FragmentColors<2>& out) {
        out[0] = {f.varyings[0], 0, 0, 1};
        out[1] = {f.ddx[0], f.ddy[0], 0, 1};
        return true;
      },
      layout);
  return fb;
}

TEST(Derivatives, AreTheDifferencesAcrossEachQuad) {
  // A plane receding in perspective, s running along it.
  const glm::mat4 mvp = glm::perspective(1.0f, 1.0f, 0.5f, 20.0f) *
                        glm::lookAt(glm::vec3(0, -3, 1.2f), glm::vec3(0, 2, 0), glm::vec3(0, 0, 1));
  const std::vector<V> plane = {{{-2, -1, 0}, 0}, {{2, -1, 0}, 1}, {{2, 6, 0}, 3},
                                {{-2, -1, 0}, 0}, {{2, 6, 0}, 3},  {{-2, 6, 0}, 2}};
  const Framebuffer fb = render_derivatives(plane, mvp, Primitive::kTriangles);
  const ImageRgbaF32& s = fb.color_f32(0);
  const ImageRgbaF32& d = fb.color_f32(1);
  int checked = 0;
  for (int y = 0; y + 1 < 64; y += 2) {
    for (int x = 0; x + 1 < 64; x += 2) {
      // Quads whose four pixels are all covered: the derivatives are their differences.
      bool all = true;
      for (int k = 0; k < 4; ++k) all = all && s(x + k % 2, y + k / 2).a > 0;
      if (!all) continue;
      ++checked;
      const float ddx = s(x + 1, y).r - s(x, y).r, ddy = s(x, y + 1).r - s(x, y).r;
      // Identical where one triangle covers the quad; a quad on the shared diagonal holds
      // values of both triangles, whose planes agree only to float rounding.
      for (int k = 0; k < 4; ++k) {
        const glm::vec4 g = d(x + k % 2, y + k / 2);
        ASSERT_NEAR(g.x, ddx, 1e-4f * (1 + std::abs(ddx))) << x << ", " << y;
        ASSERT_NEAR(g.y, ddy, 1e-4f * (1 + std::abs(ddy))) << x << ", " << y;
      }
    }
  }
  EXPECT_GT(checked, 100);
  // Under perspective, s changes faster per pixel far from the eye (up the image).
  int bottom = 64, top = -1;
  for (int y = 0; y < 64; ++y) {
    if (s(32, y).a > 0) bottom = std::min(bottom, y), top = y;
  }
  ASSERT_GT(top - bottom, 20);
  EXPECT_GT(std::abs(d(32, top - 2).y), std::abs(d(32, bottom + 2).y) * 1.5f);
}

TEST(Derivatives, OfLinesFollowTheMajorAxis) {
  const glm::mat4 ortho = glm::ortho(0.0f, 64.0f, 0.0f, 64.0f, -1.0f, 1.0f);
  const Framebuffer fb =
      render_derivatives({{{0, 10.5f, 0}, 0}, {{64, 20.5f, 0}, 1}}, ortho, Primitive::kLines);
  const ImageRgbaF32& d = fb.color_f32(1);
  int lit = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (fb.color_f32(0)(x, y).a == 0) continue;
      ++lit;
      EXPECT_NEAR(d(x, y).x, 1.0f / 64, 1e-6f);
      EXPECT_NEAR(d(x, y).y, 0, 1e-6f);
    }
  }
  EXPECT_EQ(lit, 64);
}

TEST(Derivatives, AreZeroUnlessAskedFor) {
  Framebuffer fb(8, 8, FramebufferFormat{.colors = {ColorFormat::kRgba32F}});
  Renderer r(0);
  std::vector<testing::ColoredVertex> v = {{testing::pixel(0, 0, 8, 8), {0, 0, 0, 1}},
                                           {testing::pixel(8, 0, 8, 8), {1, 0, 0, 1}},
                                           {testing::pixel(0, 8, 8, 8), {0, 1, 0, 1}}};
  testing::draw(r, fb, v, Primitive::kTriangles, [](const Fragment<4>& f, glm::vec4& out) {
    out = {f.ddx[0], f.ddy[1], 0, 1};
    return true;
  });
  EXPECT_EQ(fb.color_f32()(1, 1), glm::vec4(0, 0, 0, 1));
}

}  // namespace
}  // namespace facet::pipeline
