// Golden pictures of texturing, each case in its own panel: the six minification filters on a
// floor receding to the horizon (exact λ), the four wrap modes with a border colour on a quad
// whose coordinates run from −1 to 2, and NEAREST and LINEAR magnification. The filters and
// wraps are also held to Mesa's output in texture_parity_test.cpp.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/texture_environment.hpp"
#include "support/golden.hpp"

namespace facet::pipeline {
namespace {

constexpr int kPanel = 96;

struct V {
  glm::vec4 position;  // clip space within the panel's viewport
  glm::vec2 st;
};

void panel(Renderer& r, Framebuffer& fb, int column, int row, const std::vector<V>& v,
           const TextureUnit& unit) {
  r.state().viewport = {column * kPanel, row * kPanel, kPanel, kPanel};
  r.state().scissor = ScissorRect{column * kPanel, row * kPanel, kPanel, kPanel};
  DrawCall<V> call;
  call.vertices = v;
  VaryingLayout<2> layout;
  layout.derivatives = true;
  r.draw(
      fb, call,
      [](const V& in) {
        ShadedVertex<2> out;
        out.position = in.position;
        out.varyings = {in.st.s, in.st.t};
        return out;
      },
      [&unit](const Fragment<2>& f, glm::vec4& c) {
        c = apply_texture_unit(unit, {1, 1, 1, 1}, {f.varyings[0], f.varyings[1], 0, 1},
                               {f.ddx[0], f.ddx[1], 0, 0}, {f.ddy[0], f.ddy[1], 0, 0});
        return true;
      },
      layout);
}

std::vector<V> quad(const glm::mat4& mvp, glm::vec2 corner0, glm::vec2 corner1, float s0,
                    float s1) {
  const V a{mvp * glm::vec4(corner0.x, corner0.y, 0, 1), {s0, s0}};
  const V b{mvp * glm::vec4(corner1.x, corner0.y, 0, 1), {s1, s0}};
  const V c{mvp * glm::vec4(corner1.x, corner1.y, 0, 1), {s1, s1}};
  const V d{mvp * glm::vec4(corner0.x, corner1.y, 0, 1), {s0, s1}};
  return {a, b, c, a, c, d};
}

// A 16×16 texture that shows its orientation: a checkerboard of two blues with a red first
// column (s = 0) and a yellow top row (t = 1).
Texture marked_texture() {
  std::vector<std::uint8_t> data;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      std::uint8_t c[4] = {40, 60, 200, 255};
      if (((x / 2) + (y / 2)) % 2) c[0] = 120, c[1] = 170, c[2] = 255;
      if (x == 0) c[0] = 230, c[1] = 30, c[2] = 30;
      if (y == 15) c[0] = 250, c[1] = 220, c[2] = 40;
      data.insert(data.end(), c, c + 4);
    }
  Texture t(TextureTarget::k2d, TextureFormat::kRgba8);
  t.set_image(0, 16, 16, 1, std::span<const std::uint8_t>(data));
  t.generate_mipmaps();
  return t;
}

TEST(TextureGolden, FiltersWrapsAndMagnification) {
  Framebuffer fb(6 * kPanel, 2 * kPanel);
  fb.clear_color({0.1f, 0.1f, 0.1f, 1});
  Renderer r(2);
  const Texture t = marked_texture();
  using F = TextureFilter;
  // Row 0: the floor, minified ever more towards the top.
  // The quad's (x, y) becomes the floor's (x, −1, −y), seen from just above it, looking down.
  const glm::mat4 floor =
      glm::perspective(glm::radians(60.0f), 1.0f, 0.2f, 80.0f) *
      glm::lookAt(glm::vec3(0, 0, 0), glm::vec3(0, -0.5f, -1), glm::vec3(0, 1, 0)) *
      glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 0, 1, 0),
                glm::vec4(0, -1, 0, 1));
  const F filters[] = {F::kNearest,
                       F::kLinear,
                       F::kNearestMipmapNearest,
                       F::kLinearMipmapNearest,
                       F::kNearestMipmapLinear,
                       F::kLinearMipmapLinear};
  for (int i = 0; i < 6; ++i) {
    TextureUnit unit;
    unit.texture = &t;
    unit.sampler.min_filter = filters[i];
    panel(r, fb, i, 1, quad(floor, {-8, 0}, {8, 60}, 0, 16), unit);
  }
  // Row 1: the wraps, then magnification.
  const glm::mat4 flat(1);
  const TextureWrap wraps[] = {TextureWrap::kRepeat, TextureWrap::kMirroredRepeat,
                               TextureWrap::kClampToEdge, TextureWrap::kClampToBorder};
  for (int i = 0; i < 4; ++i) {
    TextureUnit unit;
    unit.texture = &t;
    unit.sampler.min_filter = unit.sampler.mag_filter = F::kNearest;
    unit.sampler.wrap_s = unit.sampler.wrap_t = wraps[i];
    unit.sampler.border_color = {0.9f, 0.5f, 0.1f, 1};
    panel(r, fb, i, 0, quad(flat, {-0.9f, -0.9f}, {0.9f, 0.9f}, -1, 2), unit);
  }
  for (int i = 0; i < 2; ++i) {
    TextureUnit unit;
    unit.texture = &t;
    unit.sampler.mag_filter = i == 0 ? F::kNearest : F::kLinear;
    panel(r, fb, 4 + i, 0, quad(flat, {-0.9f, -0.9f}, {0.9f, 0.9f}, 0.1f, 0.45f), unit);
  }
  FACET_EXPECT_GOLDEN(fb.color(), "pipeline_texture_filters_wraps",
                      facet::testing::GoldenTolerance{1, 16});
}

}  // namespace
}  // namespace facet::pipeline
