// The stencil test and operations, logic ops and colour masks through the renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/vec2.hpp>

#include "facet/pipeline/logic_op.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/stencil.hpp"

namespace facet::pipeline {
namespace {

struct V {
  glm::vec2 p;  // clip-space x, y
};

// Draws triangles (clip-space corners) in one colour; `keep` says which fragments survive the
// shader (the others are discarded).
template <typename Keep>
void draw(Renderer& r, Framebuffer& fb, const std::vector<V>& v, glm::vec4 color, Keep keep) {
  DrawCall<V> call;
  call.vertices = v;
  r.draw(
      fb, call,
      [](const V& in) {
        ShadedVertex<0> out;
        out.position = {in.p, 0, 1};
        return out;
      },
      [color, keep](const Fragment<0>& f, glm::vec4& c) {
        c = color;
        return keep(f);
      });
}
void draw(Renderer& r, Framebuffer& fb, const std::vector<V>& v, glm::vec4 color) {
  draw(r, fb, v, color, [](const Fragment<0>&) { return true; });
}

const std::vector<V> kFull = {{{-1, -1}}, {{1, -1}}, {{1, 1}}, {{-1, -1}}, {{1, 1}}, {{-1, 1}}};
const std::vector<V> kLeftHalf = {{{-1, -1}}, {{0, -1}}, {{0, 1}}, {{-1, -1}}, {{0, 1}}, {{-1, 1}}};

TEST(FragmentOperations, StencilMasksLaterDrawing) {
  Framebuffer fb(16, 16);
  fb.clear_color({0, 0, 0, 1});
  fb.clear_stencil(0);
  Renderer r(1);
  // Pass 1: write 1 into the stencil where the left half is, without touching colour.
  r.state().stencil.enabled = true;
  r.state().stencil.front = {
      CompareFunc::kAlways, 1, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kKeep, StencilOp::kReplace};
  r.state().color_mask = {false, false, false, false};
  draw(r, fb, kLeftHalf, {1, 1, 1, 1});
  EXPECT_EQ(fb.color()(3, 3), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(fb.stencil()(3, 3), 1);
  EXPECT_EQ(fb.stencil()(12, 3), 0);
  // Pass 2: a full-screen red quad where the stencil equals 1.
  r.state().color_mask = {true, true, true, true};
  r.state().stencil.front = {CompareFunc::kEqual, 1, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kKeep,
                             StencilOp::kKeep};
  draw(r, fb, kFull, {1, 0, 0, 1});
  EXPECT_EQ(fb.color()(3, 3), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(fb.color()(12, 3), (Rgba8{0, 0, 0, 255}));
}

TEST(FragmentOperations, StencilCountsOverlapsAndSkipsDiscardedFragments) {
  Framebuffer fb(16, 16);
  fb.clear_stencil(0);
  Renderer r(0);
  r.state().stencil.enabled = true;
  r.state().stencil.front.depth_pass = StencilOp::kIncrement;
  draw(r, fb, kFull, {1, 1, 1, 1});
  draw(r, fb, kLeftHalf, {1, 1, 1, 1});
  // Discarded fragments leave the stencil alone.
  draw(r, fb, kFull, {1, 1, 1, 1}, [](const Fragment<0>& f) { return f.frag_coord.y > 8; });
  EXPECT_EQ(fb.stencil()(2, 2), 2);
  EXPECT_EQ(fb.stencil()(2, 12), 3);
  EXPECT_EQ(fb.stencil()(12, 2), 1);
  // A failing depth test runs the depth-fail operation.
  r.state().depth_test = true;
  r.state().depth_func = CompareFunc::kNever;
  r.state().stencil.front.depth_fail = StencilOp::kZero;
  draw(r, fb, kLeftHalf, {1, 1, 1, 1});
  EXPECT_EQ(fb.stencil()(2, 2), 0);
  EXPECT_EQ(fb.stencil()(12, 2), 1);
}

// An occlusion query's count: the samples that pass the stencil and depth tests and that the
// shader keeps, the same on any thread count, and with multisampling per sample.
TEST(FragmentOperations, SamplesPassedCountsWhatPassesTheTests) {
  for (const int threads : {0, 1, 2}) {
    SCOPED_TRACE(threads);
    Framebuffer fb(64, 64);
    fb.clear_depth(1);
    Renderer r(threads);
    SampleCounter passed{0};
    r.state().samples_passed = &passed;
    draw(r, fb, kLeftHalf, {1, 1, 1, 1});
    EXPECT_EQ(passed.load(), 32u * 64u);
    passed = 0;
    draw(r, fb, kFull, {1, 1, 1, 1}, [](const Fragment<0>& f) { return f.frag_coord.y < 16; });
    EXPECT_EQ(passed.load(), 64u * 16u);
    // Behind what is drawn: nothing passes; the stencil test counts too.
    r.state().depth_test = true;
    passed = 0;
    draw(r, fb, kFull, {1, 1, 1, 1});  // at depth ½: LESS passes where 1 is stored
    EXPECT_EQ(passed.load(), 64u * 64u);
    passed = 0;
    draw(r, fb, kFull, {1, 1, 1, 1});
    EXPECT_EQ(passed.load(), 0u);
    r.state().depth_test = false;
    fb.clear_stencil(0);
    r.state().stencil.enabled = true;
    r.state().stencil.front.func = CompareFunc::kNever;
    passed = 0;
    draw(r, fb, kFull, {1, 1, 1, 1});
    EXPECT_EQ(passed.load(), 0u);
  }
  Framebuffer fb(16, 16, 4);
  Renderer r(1);
  SampleCounter passed{0};
  r.state().samples_passed = &passed;
  draw(r, fb, kFull, {1, 1, 1, 1});
  EXPECT_EQ(passed.load(), 16u * 16u * 4u);
}

// A shader that replaces its fragment's depth with x / 16 (writes_depth in shader.hpp), or
// with `fixed` where that is not NaN.
struct DepthShader {
  glm::vec4 color;
  float fixed = std::numeric_limits<float>::quiet_NaN();
  bool writes_depth() const { return true; }
  bool operator()(Fragment<0>& f, glm::vec4& c) const {
    f.frag_coord.z = std::isnan(fixed) ? f.frag_coord.x / 16 : fixed;
    c = color;
    return true;
  }
};

void draw_depth(Renderer& r, Framebuffer& fb, const DepthShader& shader) {
  DrawCall<V> call;
  call.vertices = kFull;
  r.draw(
      fb, call,
      [](const V& in) {
        ShadedVertex<0> out;
        out.position = {in.p, -1, 1};  // window depth 0, which the shader replaces
        return out;
      },
      shader);
}

TEST(FragmentOperations, AShadersDepthIsTestedAndWrittenInsteadOfTheInterpolatedOne) {
  for (const int samples : {1, 4}) {
    Framebuffer fb(16, 16, samples);
    fb.clear_color({0, 0, 0, 1});
    fb.clear_depth(0.5f);
    fb.clear_stencil(0);
    Renderer r(1);
    r.state().depth_test = true;
    r.state().depth_func = CompareFunc::kLess;
    // Where the depth fails the stencil takes 1, where it passes 2.
    r.state().stencil.enabled = true;
    r.state().stencil.front = {
        CompareFunc::kAlways, 2, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kIncrement,
        StencilOp::kReplace};
    draw_depth(r, fb, {{1, 0, 0, 1}});
    fb.resolve();
    for (const int x : {0, 5, 7, 8, 12, 15}) {
      const float centre = (static_cast<float>(x) + 0.5f) / 16;
      const bool passes = centre < 0.5f;
      EXPECT_EQ(fb.color()(x, 4), passes ? (Rgba8{255, 0, 0, 255}) : (Rgba8{0, 0, 0, 255}))
          << samples << " samples, x " << x;
      EXPECT_EQ(fb.stencil()(x, 4), passes ? 2 : 1) << samples << " samples, x " << x;
      EXPECT_FLOAT_EQ(fb.depth()(x, 4), passes ? centre : 0.5f) << x;
    }
    // Depths past [0, 1] are clamped before the test: 2 is 1, not less than 1; −1 is 0.
    r.state().stencil.enabled = false;
    fb.clear_depth(1);
    draw_depth(r, fb, {{0, 1, 0, 1}, 2.0f});
    fb.resolve();
    EXPECT_EQ(fb.color()(3, 3), (Rgba8{255, 0, 0, 255})) << samples;
    draw_depth(r, fb, {{0, 0, 1, 1}, -1.0f});
    fb.resolve();
    EXPECT_EQ(fb.color()(3, 3), (Rgba8{0, 0, 255, 255})) << samples;
    EXPECT_EQ(fb.depth()(3, 3), 0.0f) << samples;
  }
}

TEST(FragmentOperations, FrontAndBackStencilStates) {
  Framebuffer fb(8, 8);
  fb.clear_stencil(0);
  Renderer r(0);
  r.state().stencil.enabled = true;
  r.state().stencil.front = {
      CompareFunc::kAlways, 5, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kKeep, StencilOp::kReplace};
  r.state().stencil.back = {CompareFunc::kAlways, 9, 0xFF, 0x0F, StencilOp::kKeep, StencilOp::kKeep,
                            StencilOp::kReplace};
  const std::vector<V> clockwise = {{{-1, -1}}, {{-1, 1}}, {{1, 1}}};
  draw(r, fb, clockwise, {1, 1, 1, 1});
  EXPECT_EQ(fb.stencil()(1, 5), 9);  // the back state, through its write mask
}

TEST(FragmentOperations, StencilArithmetic) {
  const StencilFace s{CompareFunc::kLess, 0x35, 0x0F, 0xF0};
  EXPECT_TRUE(stencil_test(s, 0x06));                            // 5 < 6 under the value mask
  EXPECT_FALSE(stencil_test(s, 0xF5));                           // 5 < 5 fails
  EXPECT_EQ(stencil_apply(StencilOp::kReplace, s, 0x0A), 0x3A);  // high nibble only
  const StencilFace all{};
  EXPECT_EQ(stencil_apply(StencilOp::kIncrement, all, 255), 255);
  EXPECT_EQ(stencil_apply(StencilOp::kIncrementWrap, all, 255), 0);
  EXPECT_EQ(stencil_apply(StencilOp::kDecrement, all, 0), 0);
  EXPECT_EQ(stencil_apply(StencilOp::kDecrementWrap, all, 0), 255);
  EXPECT_EQ(stencil_apply(StencilOp::kInvert, all, 0x0F), 0xF0);
}

TEST(FragmentOperations, LogicOps) {
  const std::uint8_t s = 0b1100'1010, d = 0b1010'0110;
  EXPECT_EQ(logic_op(LogicOp::kXor, s, d), s ^ d);
  EXPECT_EQ(logic_op(LogicOp::kNand, s, d), static_cast<std::uint8_t>(~(s & d)));
  EXPECT_EQ(logic_op(LogicOp::kOrReverse, s, d), static_cast<std::uint8_t>(s | ~d));
  EXPECT_EQ(logic_op(LogicOp::kSet, s, d), 0xFF);
  EXPECT_EQ(logic_op(LogicOp::kNoop, s, d), d);
  // XOR drawing twice restores the picture (the classic rubber band).
  Framebuffer fb(8, 8);
  fb.clear_color({0.2f, 0.4f, 0.6f, 1});
  const Rgba8 before = fb.color()(3, 3);
  Renderer r(0);
  r.state().logic_op = LogicOp::kXor;
  draw(r, fb, kFull, {1, 0.5f, 0.25f, 1});
  EXPECT_NE(fb.color()(3, 3), before);
  draw(r, fb, kFull, {1, 0.5f, 0.25f, 1});
  EXPECT_EQ(fb.color()(3, 3), before);
}

TEST(FragmentOperations, ColourMaskPerChannel) {
  Framebuffer fb(4, 4);
  fb.clear_color({0, 0, 0, 0});
  Renderer r(0);
  r.state().color_mask = {true, false, true, false};
  draw(r, fb, kFull, {1, 1, 1, 1});
  EXPECT_EQ(fb.color()(1, 1), (Rgba8{255, 0, 255, 0}));
}

TEST(FragmentOperations, ClearsHonourScissorAndMasks) {
  Framebuffer fb(8, 8);
  fb.clear_color({0, 0, 0, 0});
  fb.clear_depth(1);
  fb.clear_stencil(0);
  Renderer r(0);
  r.state().scissor = ScissorRect{2, 2, 3, 3};
  r.state().color_mask = {true, false, false, true};
  r.state().stencil.front.write_mask = 0x0F;
  r.clear(fb, {glm::vec4(1), 0.25f, std::uint8_t{0xFF}});
  EXPECT_EQ(fb.color()(3, 3), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(fb.color()(6, 6), (Rgba8{0, 0, 0, 0}));
  EXPECT_FLOAT_EQ(fb.depth()(3, 3), 0.25f);
  EXPECT_FLOAT_EQ(fb.depth()(1, 1), 1.0f);
  EXPECT_EQ(fb.stencil()(4, 4), 0x0F);
  r.state().depth_write = false;
  r.clear(fb, {std::nullopt, 0.75f, std::nullopt});
  EXPECT_FLOAT_EQ(fb.depth()(3, 3), 0.25f);  // the depth mask holds
}

TEST(FragmentOperations, ClearsEveryRowOfTheScissorOnAnyThreadCount) {
  // Rows in bands on the workers: every row of a scissor rectangle taller than several bands is
  // cleared, and nothing outside it, through full and partial masks alike, in an RGBA8 and an
  // RGBA32F attachment.
  FramebufferFormat format;
  format.colors = {ColorFormat::kRgba8, ColorFormat::kRgba32F};
  for (int threads : {0, 2}) {
    Framebuffer fb(50, 203, format);
    fb.clear_color({0, 0, 0, 0});
    fb.clear_depth(1);
    fb.clear_stencil(0);
    Renderer r(threads);
    r.state().scissor = ScissorRect{3, 5, 40, 190};
    r.clear(fb, {glm::vec4(0, 1, 0, 1), 0.5f, std::uint8_t{9}});
    r.state().color_mask = {true, false, false, false};
    r.state().stencil.front.write_mask = 0x0C;
    r.clear(fb, {glm::vec4(1, 0, 0, 0), std::nullopt, std::uint8_t{0xFF}});
    for (int y = 0; y < fb.height(); ++y) {
      for (int x = 0; x < fb.width(); ++x) {
        const bool inside = x >= 3 && x < 43 && y >= 5 && y < 195;
        ASSERT_EQ(fb.color()(x, y), inside ? (Rgba8{255, 255, 0, 255}) : (Rgba8{0, 0, 0, 0}))
            << x << "," << y << ", " << threads << " threads";
        ASSERT_EQ(fb.color_f32(1)(x, y), inside ? glm::vec4(1, 1, 0, 1) : glm::vec4(0))
            << x << "," << y << ", " << threads << " threads";
        ASSERT_FLOAT_EQ(fb.depth()(x, y), inside ? 0.5f : 1.0f) << x << "," << y;
        ASSERT_EQ(fb.stencil()(x, y), inside ? 0x0D : 0) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace facet::pipeline
