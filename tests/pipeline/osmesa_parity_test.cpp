// Facet's pipeline against Mesa's llvmpipe (through OSMesa) on the same triangles: both follow
// GL's rasterization rules, so coverage must agree on at least 99.9% of pixels; the rest are
// pixel centres that lie on an edge within the two renderers' different sub-pixel rounding.
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/pipeline/renderer.hpp"
#include "reference/osmesa_reference.hpp"

namespace facet::pipeline {
namespace {

using reference::OsmesaVertex;

// The state beyond the options that both renderers share.
struct FacetOptions {
  CompareFunc depth_func = CompareFunc::kLess;
  std::optional<LogicOp> logic_op;
  glm::vec4 clear_color{0, 0, 0, 1};
};

ImageRgba8 facet_triangles(int w, int h, const std::vector<OsmesaVertex>& v,
                           const reference::OsmesaOptions& mesa, const FacetOptions& options = {}) {
  // Mesa's depth buffer has 24 bits.
  Framebuffer fb(w, h, FramebufferFormat{.depth = DepthFormat::kD24});
  fb.clear_color(options.clear_color);
  fb.clear_depth(mesa.clear_depth);
  Renderer r(2);
  r.state().depth_test = mesa.depth_test;
  r.state().depth_func = options.depth_func;
  r.state().logic_op = options.logic_op;
  const bool flat = mesa.flat;
  const glm::mat4 ortho = glm::ortho(0.0f, float(w), 0.0f, float(h), -1.0f, 1.0f);
  DrawCall<OsmesaVertex> call;
  call.vertices = v;
  VaryingLayout<4> layout;
  if (flat) layout.modes.fill(Interpolation::kFlat);
  r.draw(
      fb, call,
      [ortho](const OsmesaVertex& p) {
        ShadedVertex<4> out;
        out.position = ortho * glm::vec4(p.position, 1);
        out.varyings = {p.color.r, p.color.g, p.color.b, p.color.a};
        return out;
      },
      [](const Fragment<4>& f, glm::vec4& color) {
        color = {f.varyings[0], f.varyings[1], f.varyings[2], f.varyings[3]};
        return true;
      },
      layout);
  return std::move(fb.color());
}

// Each triangle at one depth; `depth_levels` > 0 draws the depths from that many values, so
// that equal depths occur.
std::vector<OsmesaVertex> random_triangles(int count, int w, int h, std::uint32_t seed,
                                           int depth_levels = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> x(-20, float(w) + 20), y(-20, float(h) + 20),
      z(-0.9f, 0.9f);
  std::uniform_int_distribution<int> z_level(0, std::max(depth_levels - 1, 0));
  std::uniform_int_distribution<int> level(1, 255);
  std::vector<OsmesaVertex> v;
  for (int i = 0; i < count; ++i) {
    // Flat colours exactly representable in 8 bits, so both renderers store the same value.
    auto channel = [&] { return static_cast<float>(level(rng)) / 255.0f; };
    const glm::vec4 c{channel(), channel(), channel(), 1};
    const float depth = depth_levels > 0 ? -0.8f + 0.4f * static_cast<float>(z_level(rng)) : z(rng);
    for (int k = 0; k < 3; ++k) v.push_back({{x(rng), y(rng), depth}, c});
  }
  return v;
}

// Pixels other than the clear colour.
int drawn(const ImageRgba8& image, glm::vec4 clear) {
  const Rgba8 c = to_rgba8(clear);
  int n = 0;
  for (const Rgba8& p : image.pixels()) n += !(p == c);
  return n;
}

double agreement(const ImageRgba8& a, const ImageRgba8& b) {
  std::int64_t same = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) same += a(x, y) == b(x, y);
  }
  return double(same) / (double(a.width()) * a.height());
}

TEST(OsmesaParity, FlatColouredTrianglesCoverTheSamePixels) {
  const auto v = random_triangles(300, 256, 256, 3);
  const reference::OsmesaOptions options{.flat = true};
  const ImageRgba8 mesa = reference::osmesa_triangles(256, 256, v, {0, 0, 0, 1}, options);
  const ImageRgba8 ours = facet_triangles(256, 256, v, options);
  EXPECT_GE(agreement(ours, mesa), 0.999);
}

TEST(OsmesaParity, WithTheDepthTest) {
  const auto v = random_triangles(300, 256, 256, 4);
  const reference::OsmesaOptions options{.flat = true, .depth_test = true};
  const ImageRgba8 mesa = reference::osmesa_triangles(256, 256, v, {0, 0, 0, 1}, options);
  const ImageRgba8 ours = facet_triangles(256, 256, v, options);
  EXPECT_GE(agreement(ours, mesa), 0.999);
}

TEST(OsmesaParity, EveryDepthFunction) {
  // Depths from five levels, the buffer cleared to the middle one: every function both passes
  // and fails somewhere, EQUAL included.
  const auto v = random_triangles(200, 128, 128, 5, 5);
  const std::pair<CompareFunc, unsigned> funcs[] = {
      {CompareFunc::kNever, 0x0200},        {CompareFunc::kLess, 0x0201},
      {CompareFunc::kEqual, 0x0202},        {CompareFunc::kLessEqual, 0x0203},
      {CompareFunc::kGreater, 0x0204},      {CompareFunc::kNotEqual, 0x0205},
      {CompareFunc::kGreaterEqual, 0x0206}, {CompareFunc::kAlways, 0x0207}};
  for (const auto& [func, gl] : funcs) {
    const reference::OsmesaOptions options{
        .flat = true, .depth_test = true, .depth_func = gl, .clear_depth = 0.5f};
    const ImageRgba8 mesa = reference::osmesa_triangles(128, 128, v, {0, 0, 0, 1}, options);
    const ImageRgba8 ours = facet_triangles(128, 128, v, options, {.depth_func = func});
    EXPECT_GE(agreement(ours, mesa), 0.999) << "depth function " << gl;
    if (func == CompareFunc::kNever) {
      EXPECT_EQ(drawn(ours, {0, 0, 0, 1}), 0);
    } else {
      EXPECT_GT(drawn(ours, {0, 0, 0, 1}), 500) << "depth function " << gl;
    }
  }
}

TEST(OsmesaParity, EveryLogicOp) {
  const auto v = random_triangles(60, 96, 96, 6);
  for (int op = 0; op < 16; ++op) {
    const reference::OsmesaOptions options{.flat = true,
                                           .logic_op = 0x1500u + static_cast<unsigned>(op)};
    const glm::vec4 clear{0.2f, 0.6f, 0.4f, 1};
    const ImageRgba8 mesa = reference::osmesa_triangles(96, 96, v, clear, options);
    const ImageRgba8 ours = facet_triangles(
        96, 96, v, options, {.logic_op = static_cast<LogicOp>(op), .clear_color = clear});
    EXPECT_GE(agreement(ours, mesa), 0.999) << "logic op " << op;
    if (static_cast<LogicOp>(op) != LogicOp::kNoop) {
      EXPECT_GT(drawn(ours, clear), 500) << op;
    }
  }
}

}  // namespace
}  // namespace facet::pipeline
