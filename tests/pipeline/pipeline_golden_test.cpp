// Golden pictures of the pipeline, each case in its own panel of one image: every primitive type;
// every blend equation and a range of blend factors; every depth function and stencil uses; all
// sixteen logic ops; antialiased and multisampled lines and points. (The depth functions and
// logic ops are also held to Mesa's output in osmesa_parity_test.cpp.)
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/pipeline/renderer.hpp"
#include "support/golden.hpp"

namespace facet::pipeline {
namespace {

struct V {
  glm::vec2 p;  // position within a 64×64 panel, pixels
  glm::vec4 color;
  float z = 0;  // window depth 0.5 − z / 2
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
        out.position = ortho * glm::vec4(in.p, in.z, 1);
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

// Two triangles filling the rectangle [x0, x1] × [y0, y1] of a panel, shaded from `from` to
// `to` along x (or along y).
std::vector<V> ramp(float x0, float y0, float x1, float y1, glm::vec4 from, glm::vec4 to,
                    bool along_x = true, float z = 0) {
  auto corner = [&](float x, float y) {
    return V{{x, y}, (along_x ? x == x1 : y == y1) ? to : from, z};
  };
  return {corner(x0, y0), corner(x1, y0), corner(x1, y1),
          corner(x0, y0), corner(x1, y1), corner(x0, y1)};
}

std::vector<V> rect(float x0, float y0, float x1, float y1, glm::vec4 c, float z = 0) {
  return ramp(x0, y0, x1, y1, c, c, true, z);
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
    panel(r, fb, i % 5, i / 5, ramp(0, 0, 64, 64, {1, 0.2f, 0, 1}, {0, 0.4f, 1, 0.3f}),
          Primitive::kTriangles);
  }
  // The source: a vertical ramp of colour and alpha, blended.
  for (int i = 0; i < 10; ++i) {
    r.state().blend = modes[i];
    panel(r, fb, i % 5, i / 5,
          ramp(8, 8, 56, 56, {0.1f, 0.9f, 0.3f, 0.1f}, {0.9f, 0.1f, 0.8f, 0.9f}, false),
          Primitive::kTriangles);
    r.state().blend = {};
  }
  FACET_EXPECT_GOLDEN(fb.color(), "pipeline_blend_modes", facet::testing::GoldenTolerance{1, 16});
}

TEST(PipelineGolden, DepthFunctionsAndStencil) {
  Framebuffer fb(4 * kPanel, 3 * kPanel);
  fb.clear_color({0.08f, 0.08f, 0.1f, 1});
  fb.clear_depth(1);
  Renderer r(2);
  const CompareFunc funcs[] = {CompareFunc::kNever,        CompareFunc::kLess,
                               CompareFunc::kEqual,        CompareFunc::kLessEqual,
                               CompareFunc::kGreater,      CompareFunc::kNotEqual,
                               CompareFunc::kGreaterEqual, CompareFunc::kAlways};
  // Each depth panel: a red ramp in depth from left (near) to right (far), then a flat green
  // square at the middle depth drawn with the panel's function.
  for (int i = 0; i < 8; ++i) {
    r.state().depth_test = true;
    r.state().depth_func = CompareFunc::kLess;
    panel(r, fb, i % 4, 2 - i / 4,
          {{{4, 4}, {1, 0, 0, 1}, 0.9f},
           {{60, 4}, {0.4f, 0, 0, 1}, -0.9f},
           {{60, 60}, {0.4f, 0, 0, 1}, -0.9f},
           {{4, 4}, {1, 0, 0, 1}, 0.9f},
           {{60, 60}, {0.4f, 0, 0, 1}, -0.9f},
           {{4, 60}, {1, 0, 0, 1}, 0.9f}},
          Primitive::kTriangles);
    r.state().depth_func = funcs[i];
    panel(r, fb, i % 4, 2 - i / 4, rect(14, 14, 50, 50, {0.2f, 0.9f, 0.3f, 1}),
          Primitive::kTriangles);
  }
  r.state().depth_test = false;
  // Stencil panels, bottom row. 0: a mask drawn with REPLACE (colour writes off), then a blue
  // quad through EQUAL. 1: the same through NOTEQUAL. 2: overlapping squares counted with INCR,
  // then each count shown in its own colour. 3: INVERT toggling, with separate front and back
  // operations (the back-facing square decrements with wrap).
  auto stencil_panel = [&](int column, auto&& body) {
    r.state().viewport = {column * kPanel, 0, kPanel, kPanel};
    r.state().scissor = ScissorRect{column * kPanel, 0, kPanel, kPanel};
    r.state().stencil = {};
    r.clear(fb, {.stencil = std::uint8_t{0}});  // this panel's only
    body(column);
    r.state().stencil = {};
    r.state().color_mask = {true, true, true, true};
  };
  const std::vector<V> mask = {
      {{32, 6}, {1, 1, 1, 1}}, {{58, 50}, {1, 1, 1, 1}}, {{6, 50}, {1, 1, 1, 1}}};
  auto draw_mask = [&](int column) {
    r.state().color_mask = {false, false, false, false};
    r.state().stencil.enabled = true;
    r.state().stencil.front = {
        CompareFunc::kAlways, 1, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kKeep,
        StencilOp::kReplace};
    r.state().stencil.back = r.state().stencil.front;
    panel(r, fb, column, 0, mask, Primitive::kTriangles);
    r.state().color_mask = {true, true, true, true};
  };
  for (int column : {0, 1}) {
    stencil_panel(column, [&](int c) {
      draw_mask(c);
      StencilFace test{c == 0 ? CompareFunc::kEqual : CompareFunc::kNotEqual, 1, 0xFF, 0xFF};
      r.state().stencil.front = r.state().stencil.back = test;
      panel(r, fb, c, 0, rect(2, 2, 62, 62, {0.2f, 0.4f, 1, 1}), Primitive::kTriangles);
    });
  }
  stencil_panel(2, [&](int c) {
    r.state().color_mask = {false, false, false, false};
    r.state().stencil.enabled = true;
    r.state().stencil.front = {
        CompareFunc::kAlways, 0, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kKeep,
        StencilOp::kIncrement};
    r.state().stencil.back = r.state().stencil.front;
    for (const auto& sq :
         {rect(4, 4, 40, 40, {}), rect(20, 14, 56, 50, {}), rect(12, 26, 48, 60, {})})
      panel(r, fb, c, 0, sq, Primitive::kTriangles);
    r.state().color_mask = {true, true, true, true};
    const glm::vec4 colours[] = {
        {0.9f, 0.8f, 0.2f, 1}, {0.9f, 0.4f, 0.1f, 1}, {0.8f, 0.1f, 0.1f, 1}};
    for (int count = 1; count <= 3; ++count) {
      r.state().stencil.front = {CompareFunc::kEqual, static_cast<std::uint8_t>(count), 0xFF, 0xFF};
      r.state().stencil.back = r.state().stencil.front;
      panel(r, fb, c, 0, rect(0, 0, 64, 64, colours[count - 1]), Primitive::kTriangles);
    }
  });
  stencil_panel(3, [&](int c) {
    r.state().color_mask = {false, false, false, false};
    r.state().stencil.enabled = true;
    r.state().stencil.front = {
        CompareFunc::kAlways, 0, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kKeep,
        StencilOp::kInvert};
    r.state().stencil.back = {
        CompareFunc::kAlways,     0, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kKeep,
        StencilOp::kDecrementWrap};
    panel(r, fb, c, 0, rect(6, 6, 44, 44, {}), Primitive::kTriangles);
    // Clockwise: back-facing.
    panel(r, fb, c, 0,
          {{{20, 20}, {}},
           {{20, 58}, {}},
           {{58, 58}, {}},
           {{20, 20}, {}},
           {{58, 58}, {}},
           {{58, 20}, {}}},
          Primitive::kTriangles);
    r.state().color_mask = {true, true, true, true};
    const std::pair<std::uint8_t, glm::vec4> shown[] = {{0xFF, {0.3f, 0.9f, 0.9f, 1}},
                                                        {0xFE, {0.9f, 0.3f, 0.9f, 1}},
                                                        {0x00, {0.1f, 0.1f, 0.3f, 1}}};
    for (const auto& [value, colour] : shown) {
      r.state().stencil.front = {CompareFunc::kEqual, value, 0xFF, 0xFF};
      r.state().stencil.back = r.state().stencil.front;
      panel(r, fb, c, 0, rect(0, 0, 64, 64, colour), Primitive::kTriangles);
    }
  });
  FACET_EXPECT_GOLDEN(fb.color(), "pipeline_depth_stencil", facet::testing::GoldenTolerance{1, 16});
}

TEST(PipelineGolden, LogicOps) {
  Framebuffer fb(4 * kPanel, 4 * kPanel);
  fb.clear_color({0.08f, 0.08f, 0.1f, 1});
  Renderer r(2);
  for (int op = 0; op < 16; ++op) {
    const int column = op % 4, row = 3 - op / 4;
    r.state().logic_op.reset();
    // The destination: vertical bars of four colours.
    const glm::vec4 bars[] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.2f, 0.4f, 1, 1}, {1, 1, 1, 1}};
    for (int b = 0; b < 4; ++b)
      panel(r, fb, column, row, rect(16.0f * float(b), 0, 16.0f * float(b + 1), 64, bars[b]),
            Primitive::kTriangles);
    // The source: a horizontal colour ramp, combined by the op.
    r.state().logic_op = static_cast<LogicOp>(op);
    panel(r, fb, column, row, ramp(6, 12, 58, 52, {1, 0.5f, 0, 1}, {0, 0.5f, 1, 1}),
          Primitive::kTriangles);
  }
  FACET_EXPECT_GOLDEN(fb.color(), "pipeline_logic_ops", facet::testing::GoldenTolerance{1, 16});
}

TEST(PipelineGolden, AntialiasedLinesAndPoints) {
  // Top row: smooth lines and points blended over a single-sampled framebuffer; bottom row: the
  // same drawn aliased into a 4× multisampled one, resolved.
  auto scene = [](Renderer& r, Framebuffer& fb, int row) {
    r.state().line_width = 1;
    std::vector<V> spokes;
    for (int i = 0; i < 12; ++i) {
      const float a = 0.2618f * static_cast<float>(i);
      spokes.push_back({{32, 32}, {1, 1, 1, 1}});
      spokes.push_back({{32 + 29 * std::cos(a), 32 + 29 * std::sin(a)}, {1, 0.8f, 0.3f, 1}});
    }
    panel(r, fb, 0, row, spokes, Primitive::kLines);
    r.state().line_width = 3.5f;
    panel(r, fb, 1, row, ring(5, 24, 0.2f), Primitive::kLineLoop);
    r.state().point_size = 9;
    panel(r, fb, 2, row, ring(7, 22), Primitive::kPoints);
    r.state().point_size = 2.5f;
    panel(r, fb, 3, row, ring(16, 26), Primitive::kPoints);
  };
  Framebuffer smooth(4 * kPanel, kPanel), multi(4 * kPanel, kPanel, 4);
  smooth.clear_color({0.08f, 0.08f, 0.1f, 1});
  multi.clear_color({0.08f, 0.08f, 0.1f, 1});
  Renderer r(2);
  r.state().line_smooth = r.state().point_smooth = true;
  r.state().blend = {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha,
                     BlendFactor::kOne, BlendFactor::kOneMinusSrcAlpha};
  scene(r, smooth, 0);
  r.state() = {};
  r.state().point_smooth = true;  // discs; lines are rectangles under multisampling anyway
  scene(r, multi, 0);
  multi.resolve();
  ImageRgba8 both(4 * kPanel, 2 * kPanel);
  for (int y = 0; y < kPanel; ++y) {
    for (int x = 0; x < 4 * kPanel; ++x) {
      both(x, y + kPanel) = smooth.color()(x, y);
      both(x, y) = multi.color()(x, y);
    }
  }
  FACET_EXPECT_GOLDEN(both, "pipeline_antialiased_lines_points",
                      facet::testing::GoldenTolerance{1, 16});
}

}  // namespace
}  // namespace facet::pipeline
