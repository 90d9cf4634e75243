// Golden pictures of the pipeline: every primitive type, and every blend equation and a range of
// blend factors, each in its own panel of one image.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/pipeline/renderer.hpp"
#include "support/golden.hpp"

namespace facet::pipeline {
namespace {

struct V {
  glm::vec2 p;  // position within a 64×64 panel, pixels
  glm::vec4 color;
};

constexpr int kPanel = 64;

// Draws `v` as `primitive` into panel (column, row) of `fb`.
void panel(Renderer& r, Framebuffer& fb, int column, int row, const std::vector<V>& v,
           Primitive primitive) {
  r.state().viewport = {column * kPanel, row * kPanel, kPanel, kPanel};
  r.state().scissor = ScissorRect{column * kPanel, row * kPanel, kPanel, kPanel};
  const glm::mat4 ortho = glm::ortho(0.0f, float(kPanel), 0.0f, float(kPanel), -1.0f, 1.0f);
  DrawCall<V> call;
  call.vertices = v;
  call.primitive = primitive;
  r.draw(
      fb, call,
      [ortho](const V& in) {
        ShadedVertex<4> out;
        out.position = ortho * glm::vec4(in.p, 0, 1);
        out.varyings = {in.color.r, in.color.g, in.color.b, in.color.a};
        return out;
      },
      [](const Fragment<4>& f, glm::vec4& c) {
        c = {f.varyings[0], f.varyings[1], f.varyings[2], f.varyings[3]};
        return true;
      });
}

// n points on a circle, alternately coloured.
std::vector<V> ring(int n, float radius, float phase = 0) {
  std::vector<V> v;
  for (int i = 0; i < n; ++i) {
    const float a = phase + 6.2831853f * float(i) / float(n);
    const float t = float(i) / float(n);
    v.push_back({{32 + radius * std::cos(a), 32 + radius * std::sin(a)},
                 {1 - t, 0.3f + 0.7f * t, 0.4f, 1}});
  }
  return v;
}

TEST(PipelineGolden, EveryPrimitiveType) {
  Framebuffer fb(5 * kPanel, 2 * kPanel);
  fb.clear_color({0.08f, 0.08f, 0.1f, 1});
  Renderer r(2);
  r.state().point_size = 5;
  r.state().line_width = 2;
  const std::vector<V> zig = {{{6, 10}, {1, 0, 0, 1}},  {{18, 50}, {1, 1, 0, 1}},
                              {{30, 12}, {0, 1, 0, 1}}, {{42, 54}, {0, 1, 1, 1}},
                              {{54, 14}, {0, 0, 1, 1}}, {{60, 52}, {1, 0, 1, 1}}};
  panel(r, fb, 0, 1, ring(12, 24), Primitive::kPoints);
  panel(r, fb, 1, 1, zig, Primitive::kLines);
  panel(r, fb, 2, 1, zig, Primitive::kLineStrip);
  panel(r, fb, 3, 1, ring(7, 26, 0.3f), Primitive::kLineLoop);
  panel(r, fb, 4, 1, zig, Primitive::kTriangles);
  panel(r, fb, 0, 0, zig, Primitive::kTriangleStrip);
  std::vector<V> fan = {{{32, 32}, {1, 1, 1, 1}}};
  for (const V& p : ring(9, 28)) fan.push_back(p);
  fan.push_back(fan[1]);
  panel(r, fb, 1, 0, fan, Primitive::kTriangleFan);
  panel(r, fb, 2, 0, zig, Primitive::kQuadStrip);
  const std::vector<V> quads = {{{6, 6}, {1, 0, 0, 1}},   {{28, 8}, {0, 1, 0, 1}},
                                {{26, 30}, {0, 0, 1, 1}}, {{8, 28}, {1, 1, 1, 1}},
                                {{36, 34}, {1, 1, 0, 1}}, {{58, 36}, {0, 1, 1, 1}},
                                {{56, 58}, {1, 0, 1, 1}}, {{38, 56}, {1, 1, 1, 1}}};
  panel(r, fb, 3, 0, quads, Primitive::kQuads);
  panel(r, fb, 4, 0, ring(8, 28), Primitive::kPolygon);
  FACET_EXPECT_GOLDEN(fb.color(), "pipeline_primitives", facet::testing::GoldenTolerance{1, 16});
}

TEST(PipelineGolden, BlendModes) {
  const BlendState modes[] = {
      {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha, BlendFactor::kOne,
       BlendFactor::kZero},
      {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne},
      {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
       BlendEquation::kSubtract, BlendEquation::kSubtract},
      {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
       BlendEquation::kReverseSubtract, BlendEquation::kReverseSubtract},
      {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
       BlendEquation::kMin, BlendEquation::kMin},
      {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
       BlendEquation::kMax, BlendEquation::kMax},
      {true, BlendFactor::kDstColor, BlendFactor::kZero, BlendFactor::kOne, BlendFactor::kZero},
      {true, BlendFactor::kOneMinusDstColor, BlendFactor::kOneMinusSrcColor, BlendFactor::kOne,
       BlendFactor::kZero},
      {true,
       BlendFactor::kConstantColor,
       BlendFactor::kOneMinusConstantColor,
       BlendFactor::kOne,
       BlendFactor::kZero,
       BlendEquation::kAdd,
       BlendEquation::kAdd,
       {0.2f, 0.6f, 0.9f, 0.5f}},
      {true, BlendFactor::kSrcAlphaSaturate, BlendFactor::kOne, BlendFactor::kOne,
       BlendFactor::kZero},
  };
  Framebuffer fb(5 * kPanel, 2 * kPanel);
  fb.clear_color({0.5f, 0.5f, 0.5f, 0.5f});
  Renderer r(1);
  // The destination: a horizontal colour ramp, drawn without blending.
  for (int i = 0; i < 10; ++i) {
    panel(r, fb, i % 5, i / 5,
          {{{0, 0}, {1, 0.2f, 0, 1}},
           {{64, 0}, {0, 0.4f, 1, 0.3f}},
           {{64, 64}, {0, 0.4f, 1, 0.3f}},
           {{0, 0}, {1, 0.2f, 0, 1}},
           {{64, 64}, {0, 0.4f, 1, 0.3f}},
           {{0, 64}, {1, 0.2f, 0, 1}}},
          Primitive::kTriangles);
  }
  // The source: a vertical ramp of colour and alpha, blended.
  for (int i = 0; i < 10; ++i) {
    r.state().blend = modes[i];
    panel(r, fb, i % 5, i / 5,
          {{{8, 8}, {0.1f, 0.9f, 0.3f, 0.1f}},
           {{56, 8}, {0.1f, 0.9f, 0.3f, 0.1f}},
           {{56, 56}, {0.9f, 0.1f, 0.8f, 0.9f}},
           {{8, 8}, {0.1f, 0.9f, 0.3f, 0.1f}},
           {{56, 56}, {0.9f, 0.1f, 0.8f, 0.9f}},
           {{8, 56}, {0.9f, 0.1f, 0.8f, 0.9f}}},
          Primitive::kTriangles);
    r.state().blend = {};
  }
  FACET_EXPECT_GOLDEN(fb.color(), "pipeline_blend_modes", facet::testing::GoldenTolerance{1, 16});
}

}  // namespace
}  // namespace facet::pipeline
