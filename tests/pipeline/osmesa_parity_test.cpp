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

ImageRgba8 facet_triangles(int w, int h, const std::vector<OsmesaVertex>& v, bool flat,
                           bool depth) {
  Framebuffer fb(w, h);
  fb.clear_color({0, 0, 0, 1});
  fb.clear_depth(1);
  Renderer r(2);
  r.state().depth_test = depth;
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

std::vector<OsmesaVertex> random_triangles(int count, int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> x(-20, float(w) + 20), y(-20, float(h) + 20),
      z(-0.9f, 0.9f);
  std::uniform_int_distribution<int> level(1, 255);
  std::vector<OsmesaVertex> v;
  for (int i = 0; i < count; ++i) {
    // Flat colours exactly representable in 8 bits, so both renderers store the same value.
    auto channel = [&] { return static_cast<float>(level(rng)) / 255.0f; };
    const glm::vec4 c{channel(), channel(), channel(), 1};
    const float depth = z(rng);
    for (int k = 0; k < 3; ++k) v.push_back({{x(rng), y(rng), depth}, c});
  }
  return v;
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
  const ImageRgba8 mesa = reference::osmesa_triangles(256, 256, v, {0, 0, 0, 1}, {true, false});
  const ImageRgba8 ours = facet_triangles(256, 256, v, true, false);
  EXPECT_GE(agreement(ours, mesa), 0.999);
}

TEST(OsmesaParity, WithTheDepthTest) {
  const auto v = random_triangles(300, 256, 256, 4);
  const ImageRgba8 mesa = reference::osmesa_triangles(256, 256, v, {0, 0, 0, 1}, {true, true});
  const ImageRgba8 ours = facet_triangles(256, 256, v, true, true);
  EXPECT_GE(agreement(ours, mesa), 0.999);
}

}  // namespace
}  // namespace facet::pipeline
