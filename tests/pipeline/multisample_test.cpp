// 4× and 8× multisampling: coverage at the sample positions, one shader run per pixel, depth and
// stencil per sample, and the resolve.
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/core/image_compare.hpp"
#include "facet/pipeline/renderer.hpp"

namespace facet::pipeline {
namespace {

struct V {
  glm::vec3 p;  // window coordinates
};

void draw(Renderer& r, Framebuffer& fb, const std::vector<V>& v, int* shader_runs = nullptr,
          Primitive primitive = Primitive::kTriangles) {
  const glm::mat4 ortho =
      glm::ortho(0.0f, float(fb.width()), 0.0f, float(fb.height()), -1.0f, 1.0f);
  DrawCall<V> call;
  call.vertices = v;
  call.primitive = primitive;
  r.draw(
      fb, call,
      [ortho](const V& in) {
        ShadedVertex<0> out;
        out.position = ortho * glm::vec4(in.p, 1);
        return out;
      },
      [shader_runs](const Fragment<0>&, glm::vec4& c) {
        if (shader_runs) ++*shader_runs;
        c = {1, 1, 1, 1};
        return true;
      });
}

TEST(Multisample, EdgePixelsResolveToTheirCoverage) {
  for (int samples : {4, 8}) {
    Framebuffer fb(8, 4, samples);
    fb.clear_color({0, 0, 0, 1});
    Renderer r(0);
    int runs = 0;
    // A triangle whose only edge on the canvas, x = 4.5, halves column 4.
    draw(r, fb, {{{-100, -100, 0}}, {{4.5f, -100, 0}}, {{4.5f, 100, 0}}}, &runs);
    fb.resolve();
    EXPECT_EQ(fb.color()(2, 1).r, 255);
    EXPECT_EQ(fb.color()(6, 1).r, 0);
    // Half the samples of column 4 lie left of its centre in both patterns.
    EXPECT_EQ(fb.color()(4, 1).r, 128) << samples;
    EXPECT_EQ(runs, 5 * 4) << samples;  // once per pixel with any covered sample
  }
  EXPECT_THROW(Framebuffer(4, 4, 3), Error);
}

TEST(Multisample, DepthIsPerSample) {
  // Two planes crossing inside a column: each sample keeps the nearer one.
  Framebuffer fb(4, 1, 4);
  fb.clear_color({0, 0, 0, 1});
  fb.clear_depth(1);
  Renderer r(0);
  r.state().depth_test = true;
  const std::vector<V> rising = {{{0, -1, -0.5f}}, {{4, -1, 0.5f}}, {{4, 2, 0.5f}},
                                 {{0, -1, -0.5f}}, {{4, 2, 0.5f}},  {{0, 2, -0.5f}}};
  draw(r, fb, rising);
  int samples_written = 0;
  for (int s = 0; s < 4; ++s) samples_written += fb.depth_sample(s)(1, 0) < 1;
  EXPECT_EQ(samples_written, 4);
  // Depth varies across the pixel's samples, as the plane does.
  EXPECT_NE(fb.depth_sample(0)(1, 0), fb.depth_sample(1)(1, 0));
}

TEST(Multisample, TiledAndReferenceIdentical) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-10, 140), z(-0.9f, 0.9f);
  std::vector<V> v;
  for (int i = 0; i < 900; ++i) v.push_back({{u(rng), u(rng), z(rng)}});
  auto render = [&](int threads, bool reference) {
    Framebuffer fb(130, 120, 4);
    fb.clear_color({0, 0, 0, 1});
    fb.clear_depth(1);
    Renderer r(threads);
    r.set_reference(reference);
    r.state().depth_test = true;
    r.state().blend = {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
                       BlendFactor::kOne};
    draw(r, fb, v);
    r.state().line_width = 2;
    draw(r, fb, v, nullptr, Primitive::kLines);
    fb.resolve();
    return ImageRgba8(fb.color());
  };
  const ImageRgba8 ref = render(0, true);
  for (int threads : {0, 2})
    EXPECT_TRUE(compare(render(threads, false), ref).identical()) << threads;
}

TEST(Multisample, ClearsEverySample) {
  Framebuffer fb(4, 4, 8);
  Renderer r(0);
  r.clear(fb, {glm::vec4(0, 1, 0, 1), 0.5f, std::uint8_t{7}});
  fb.resolve();
  EXPECT_EQ(fb.color()(2, 2), (Rgba8{0, 255, 0, 255}));
  for (int s = 0; s < 8; ++s) {
    EXPECT_FLOAT_EQ(fb.depth_sample(s)(1, 1), 0.5f);
    EXPECT_EQ(fb.stencil_sample(s)(1, 1), 7);
  }
}

}  // namespace
}  // namespace facet::pipeline
