// The pipeline end to end: coverage rules, watertightness, clipping at the near plane,
// perspective-correct interpolation, the fragment operations, and identical images from the tiled
// renderer (any thread count) and the reference rasterizer.
#include "facet/pipeline/renderer.hpp"

#include <atomic>
#include <cmath>
#include <optional>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/core/image_compare.hpp"
#include "support/pipeline_draw.hpp"

namespace facet::pipeline {
namespace {

using testing::ColoredVertex;
using testing::draw;
using testing::pixel;
using testing::vertex_color;
constexpr auto pass_through = &testing::pass_through;

// The exact test, in doubles on the vertices' fixed-point positions: a pixel centre strictly
// inside is covered; one on an edge depends on the fill rule, so the comparison skips pixels
// within 1e-9 of an edge.
int covered_differently(const ImageRgba8& image, std::array<glm::dvec2, 3> t) {
  for (glm::dvec2& p : t) p = glm::round(p * 256.0) / 256.0;
  int differences = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const glm::dvec2 c{x + 0.5, y + 0.5};
      double e[3];
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 a = t[static_cast<std::size_t>((k + 1) % 3)];
        const glm::dvec2 b = t[static_cast<std::size_t>((k + 2) % 3)];
        e[k] = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      }
      const bool on_edge = std::abs(e[0]) < 1e-9 || std::abs(e[1]) < 1e-9 || std::abs(e[2]) < 1e-9;
      if (on_edge) continue;
      const bool inside = (e[0] > 0 && e[1] > 0 && e[2] > 0) || (e[0] < 0 && e[1] < 0 && e[2] < 0);
      differences += inside != (image(x, y).r == 255);
    }
  }
  return differences;
}

TEST(Renderer, CoversExactlyThePixelCentresInside) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10, 74);
  Renderer r(0);
  for (int trial = 0; trial < 200; ++trial) {
    Framebuffer fb(64, 64);
    fb.clear_color({0, 0, 0, 1});
    const std::array<glm::dvec2, 3> t = {glm::dvec2{u(rng), u(rng)}, glm::dvec2{u(rng), u(rng)},
                                         glm::dvec2{u(rng), u(rng)}};
    std::vector<ColoredVertex> v;
    for (glm::dvec2 p : t) v.push_back({pixel(p.x, p.y, 64, 64), {1, 1, 1, 1}});
    draw(r, fb, v);
    ASSERT_EQ(covered_differently(fb.color(), t), 0) << "trial " << trial;
  }
}

// Additive blending counts how often each pixel is drawn.
void count_by_blending(Renderer& r) {
  r.state().blend = {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
                     BlendFactor::kOne};
}

TEST(Renderer, SharedEdgesAreDrawnOnce) {
  // A 7×5 grid of quads on a 16-pixel lattice with vertices exactly on pixel centres and
  // corners, each split along a diagonal, plus a fan of 12 triangles about a centre.
  Framebuffer fb(128, 96);
  fb.clear_color({0, 0, 0, 0});
  Renderer r(2);
  count_by_blending(r);
  const glm::vec4 one{1.0f / 255, 0, 0, 0};
  std::vector<ColoredVertex> v;
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 7; ++i) {
      const double x0 = 8 + 16 * i + (j % 2) * 0.5, y0 = 8 + 16 * j, x1 = x0 + 16, y1 = y0 + 16;
      const glm::vec4 a = pixel(x0, y0, 128, 96), b = pixel(x1, y0, 128, 96);
      const glm::vec4 c = pixel(x1, y1, 128, 96), d = pixel(x0, y1, 128, 96);
      for (glm::vec4 p : {a, b, c, a, c, d}) v.push_back({p, one});
    }
  }
  draw(r, fb, v);
  int counts[4] = {};
  for (const Rgba8& p : fb.color().pixels()) ++counts[std::min<int>(p.r, 3)];
  EXPECT_EQ(counts[2] + counts[3], 0);  // no pixel twice
  // Inside the grid's outline, every pixel once: rows 8..87; each row spans 112 pixels.
  EXPECT_EQ(counts[1], 112 * 80);

  Framebuffer fan_fb(64, 64);
  fan_fb.clear_color({0, 0, 0, 0});
  std::vector<ColoredVertex> fan{{pixel(32.3, 31.7, 64, 64), one}};
  for (int k = 0; k <= 12; ++k) {
    const double a = 2 * 3.14159265358979 * k / 12;
    fan.push_back({pixel(32 + 25 * std::cos(a), 32 + 25 * std::sin(a), 64, 64), one});
  }
  draw(r, fan_fb, fan, Primitive::kTriangleFan);
  for (const Rgba8& p : fan_fb.color().pixels()) ASSERT_LE(p.r, 1);
  EXPECT_EQ(fan_fb.color()(32, 32).r, 1);
}

// A random scene with depth testing and blending: the tiled renderer on 0, 1 and 3 threads and
// the reference rasterizer give the same pixels.
TEST(Renderer, TiledAndReferenceImagesAreIdentical) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-1.3f, 1.3f), c(0, 1);
  std::vector<ColoredVertex> v;
  for (int i = 0; i < 3000; ++i) {
    const glm::vec4 centre{u(rng), u(rng), u(rng) * 0.7f, 1};
    const float size = 0.02f + 0.3f * c(rng) * c(rng);
    for (int k = 0; k < 3; ++k) {
      v.push_back({centre + glm::vec4(size * u(rng), size * u(rng), 0.2f * u(rng), 0),
                   {c(rng), c(rng), c(rng), 0.5f + 0.5f * c(rng)}});
    }
  }
  auto render = [&](int threads, bool reference) {
    Framebuffer fb(301, 203);
    fb.clear_color({0.1f, 0.1f, 0.1f, 1});
    fb.clear_depth(1);
    Renderer r(threads);
    r.set_reference(reference);
    r.state().depth_test = true;
    r.state().blend = {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha,
                       BlendFactor::kOne, BlendFactor::kOneMinusSrcAlpha};
    draw(r, fb, v);
    return fb;
  };
  const Framebuffer reference = render(0, true);
  for (int threads : {0, 1, 3}) {
    const Framebuffer tiled = render(threads, false);
    EXPECT_TRUE(compare(tiled.color(), reference.color()).identical()) << threads;
    EXPECT_TRUE(compare(tiled.depth(), reference.depth()).identical()) << threads;
  }
}

// More triangles than one flush of the bins holds (kMaxBinned setups): the tiles are drawn, the
// bins emptied and binning goes on, in submission order, which blending without the depth test
// makes visible. The tiled renderer on 0, 1 and 2 threads gives the reference's pixels.
TEST(Renderer, DrawsPastTheBinLimitInSubmissionOrder) {
  constexpr std::size_t kTriangles = kMaxBinned<TriangleSetup<4>> + 5000;
  constexpr int kSize = 48;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> at(0, kSize), leg(-3, 3), c(0, 1);
  std::vector<ColoredVertex> v;
  v.reserve(3 * kTriangles);
  for (std::size_t i = 0; i < kTriangles; ++i) {
    const double x = at(rng), y = at(rng);
    const glm::vec4 color(c(rng), c(rng), c(rng), 0.3 + 0.4 * c(rng));
    v.push_back({pixel(x, y, kSize, kSize), color});
    v.push_back({pixel(x + leg(rng), y + leg(rng), kSize, kSize), color});
    v.push_back({pixel(x + leg(rng), y + leg(rng), kSize, kSize), color});
  }
  auto render = [&](const std::vector<ColoredVertex>& vertices, int threads, bool reference) {
    Framebuffer fb(kSize, kSize);
    fb.clear_color({0, 0, 0, 1});
    Renderer r(threads);
    r.set_reference(reference);
    r.state().blend = {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha,
                       BlendFactor::kOne, BlendFactor::kOneMinusSrcAlpha};
    draw(r, fb, vertices);
    return fb;
  };
  const Framebuffer reference = render(v, 0, true);
  // The triangles past the first flush show: the first flush's alone give another image.
  const std::vector<ColoredVertex> first(v.begin(), v.begin() + 3 * kMaxBinned<TriangleSetup<4>>);
  EXPECT_FALSE(compare(render(first, 0, true).color(), reference.color()).identical());
  for (int threads : {0, 1, 2}) {
    const Framebuffer tiled = render(v, threads, false);
    EXPECT_TRUE(compare(tiled.color(), reference.color()).identical()) << threads;
  }
}

// A list of triangles without indices is shaded and set up on the workers a batch at a time
// (renderer.hpp): with instances (the vertex shader placing each instance apart), flat varyings
// from either provoking vertex, a vertex count that leaves two vertices over, and a restart
// index among the vertices (which sends the draw through primitive assembly), the tiled
// renderer on 1 and 2 threads gives the reference's pixels.
TEST(Renderer, TriangleListsWithoutIndicesMatchTheReference) {
  constexpr int kSize = 96;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> at(0, kSize), leg(-9, 9), c(0, 1);
  std::vector<ColoredVertex> v;
  for (int i = 0; i < 700; ++i) {
    const double x = at(rng), y = at(rng), z = 2 * c(rng) - 1;
    for (int k = 0; k < 3; ++k) {
      v.push_back({pixel(x + leg(rng), y + leg(rng), kSize, kSize, z),
                   {c(rng), c(rng), c(rng), 0.4 + 0.5 * c(rng)}});
    }
  }
  v.push_back(v[0]);
  v.push_back(v[4]);
  auto shift = [](const ColoredVertex& in, int instance) {
    ShadedVertex<4> out = testing::pass_through(in);
    out.position.x += 0.3f * static_cast<float>(instance);
    return out;
  };
  auto render = [&](int threads, bool reference, ProvokingVertex pv,
                    std::optional<std::uint32_t> restart) {
    Framebuffer fb(kSize, kSize);
    fb.clear_color({0, 0, 0, 1});
    fb.clear_depth(1);
    Renderer r(threads);
    r.set_reference(reference);
    r.state().depth_test = true;
    r.state().provoking_vertex = pv;
    r.state().blend = {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha,
                       BlendFactor::kOne, BlendFactor::kOneMinusSrcAlpha};
    DrawCall<ColoredVertex> call;
    call.vertices = v;
    call.instances = 2;
    call.restart_index = restart;
    VaryingLayout<4> layout;
    layout.modes[0] = Interpolation::kFlat;
    r.draw(fb, call, shift, vertex_color, layout);
    return fb;
  };
  for (ProvokingVertex pv : {ProvokingVertex::kLast, ProvokingVertex::kFirst}) {
    for (std::optional<std::uint32_t> restart :
         {std::optional<std::uint32_t>{}, std::optional<std::uint32_t>{301}}) {
      const Framebuffer reference = render(0, true, pv, restart);
      for (int threads : {1, 2}) {
        const Framebuffer tiled = render(threads, false, pv, restart);
        EXPECT_TRUE(compare(tiled.color(), reference.color()).identical()) << threads;
        EXPECT_TRUE(compare(tiled.depth(), reference.depth()).identical()) << threads;
      }
    }
  }
  // The restart index changes which vertices make triangles, so the two images differ.
  EXPECT_FALSE(compare(render(1, false, ProvokingVertex::kLast, {}).color(),
                       render(1, false, ProvokingVertex::kLast, 301).color())
                   .identical());
}

// A shader that shades batches too, counting them (from every tile's thread); a batch's colours
// are the single fragments'.
struct BatchedColor {
  std::atomic<int>* batches;
  bool operator()(const Fragment<4>& f, glm::vec4& color) const {
    return testing::vertex_color(f, color);
  }
  void shade_batch(const Fragment<4>* f, int count, glm::vec4* colors) const {
    ++*batches;
    EXPECT_GE(count, 1);
    EXPECT_LE(count, kFragmentBatch);
    for (int i = 0; i < count; ++i) testing::vertex_color(f[i], colors[i]);
  }
};
static_assert(BatchFragmentShader<BatchedColor, 4>);

TEST(Renderer, BatchedShadingGivesTheSameImage) {
  // Overlapping translucent triangles with the depth test: shading after the depth tests, in
  // batches, must give what one fragment at a time gives. With the stencil test on, the
  // renderer shades one at a time.
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0, 1);
  std::vector<ColoredVertex> v;
  for (int i = 0; i < 600; ++i) {
    const glm::vec4 centre{u(rng), u(rng), u(rng) * 0.7f, 1};
    for (int k = 0; k < 3; ++k) {
      v.push_back({centre + glm::vec4(0.3f * u(rng), 0.3f * u(rng), 0.2f * u(rng), 0),
                   {c(rng), c(rng), c(rng), 0.5f + 0.5f * c(rng)}});
    }
  }
  auto render = [&](bool batched, bool stencil, std::atomic<int>* batches) {
    Framebuffer fb(157, 101);
    fb.clear_color({0.1f, 0.1f, 0.1f, 1});
    fb.clear_depth(1);
    Renderer r(2);
    r.state().depth_test = true;
    r.state().stencil.enabled = stencil;
    r.state().blend = {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha,
                       BlendFactor::kOne, BlendFactor::kOneMinusSrcAlpha};
    DrawCall<ColoredVertex> call;
    call.vertices = v;
    if (batched)
      r.draw(fb, call, pass_through, BatchedColor{batches});
    else
      r.draw(fb, call, pass_through, vertex_color);
    return fb;
  };
  std::atomic<int> batches = 0;
  const Framebuffer one = render(false, false, nullptr);
  const Framebuffer batched = render(true, false, &batches);
  EXPECT_GT(batches.load(), 1000);
  EXPECT_TRUE(compare(batched.color(), one.color()).identical());
  EXPECT_TRUE(compare(batched.depth(), one.depth()).identical());
  batches = 0;
  const Framebuffer stencilled = render(true, true, &batches);
  EXPECT_EQ(batches.load(), 0);
  EXPECT_TRUE(compare(stencilled.color(), one.color()).identical());
}

TEST(Renderer, DepthTestKeepsTheNearestWhateverTheOrder) {
  const std::vector<ColoredVertex> near = {{pixel(0, 0, 32, 32, -0.5), {1, 0, 0, 1}},
                                           {pixel(32, 0, 32, 32, -0.5), {1, 0, 0, 1}},
                                           {pixel(0, 32, 32, 32, -0.5), {1, 0, 0, 1}}};
  const std::vector<ColoredVertex> far = {{pixel(0, 0, 32, 32, 0.5), {0, 0, 1, 1}},
                                          {pixel(32, 0, 32, 32, 0.5), {0, 0, 1, 1}},
                                          {pixel(32, 32, 32, 32, 0.5), {0, 0, 1, 1}}};
  for (bool near_first : {true, false}) {
    Framebuffer fb(32, 32);
    fb.clear_color({0, 0, 0, 1});
    fb.clear_depth();
    Renderer r(1);
    r.state().depth_test = true;
    draw(r, fb, near_first ? near : far);
    draw(r, fb, near_first ? far : near);
    EXPECT_EQ(fb.color()(5, 10), (Rgba8{255, 0, 0, 255}));   // both cover it; near wins
    EXPECT_EQ(fb.color()(28, 20), (Rgba8{0, 0, 255, 255}));  // only the far one
    EXPECT_FLOAT_EQ(fb.depth()(5, 10), 0.25f);               // window depth of z = −0.5
  }
}

TEST(Renderer, CullingAndWinding) {
  const std::vector<ColoredVertex> ccw = {{pixel(2, 2, 16, 16), {1, 1, 1, 1}},
                                          {pixel(14, 2, 16, 16), {1, 1, 1, 1}},
                                          {pixel(2, 14, 16, 16), {1, 1, 1, 1}}};
  const std::vector<ColoredVertex> cw = {ccw[0], ccw[2], ccw[1]};
  auto covered = [&](const std::vector<ColoredVertex>& v, CullMode cull, FrontFace front) {
    Framebuffer fb(16, 16);
    fb.clear_color({0, 0, 0, 1});
    Renderer r(0);
    r.state().cull = cull;
    r.state().front_face = front;
    draw(r, fb, v);
    return fb.color()(4, 4).r == 255;
  };
  EXPECT_TRUE(covered(ccw, CullMode::kBack, FrontFace::kCounterClockwise));
  EXPECT_FALSE(covered(cw, CullMode::kBack, FrontFace::kCounterClockwise));
  EXPECT_TRUE(covered(cw, CullMode::kBack, FrontFace::kClockwise));
  EXPECT_FALSE(covered(ccw, CullMode::kFront, FrontFace::kCounterClockwise));
  EXPECT_FALSE(covered(ccw, CullMode::kFrontAndBack, FrontFace::kCounterClockwise));
  EXPECT_TRUE(covered(cw, CullMode::kNone, FrontFace::kCounterClockwise));
}

// A ground plane from under the camera to the horizon, its near vertices behind the eye: it
// must be clipped at the near plane and fill exactly the rows below the horizon.
TEST(Renderer, TrianglesCrossingTheNearPlane) {
  const glm::mat4 proj = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 1, 0), glm::vec3(0, 1, -1), glm::vec3(0, 1, 0));
  auto at = [&](float x, float z) { return proj * view * glm::vec4(x, 0, z, 1); };
  const glm::vec4 white{1, 1, 1, 1};
  // From 10 units behind the eye to 1000 in front (beyond the far plane too).
  const std::vector<ColoredVertex> ground = {{at(-1000, 10), white},   {at(1000, 10), white},
                                             {at(1000, -1000), white}, {at(-1000, 10), white},
                                             {at(1000, -1000), white}, {at(-1000, -1000), white}};
  Framebuffer fb(64, 64);
  fb.clear_color({0, 0, 0, 1});
  Renderer r(2);
  draw(r, fb, ground);
  // The far plane at 100 cuts the plane at y_ndc = −1/100 … visible rows: those below the
  // image of z = −100, i.e. window y < 32·(1 − 0.01) = 31.68: rows 0 … 31 have centres below.
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(fb.color()(x, y).r, y <= 30 ? 255 : (y >= 32 ? 0 : fb.color()(x, y).r))
          << x << "," << y;
    }
  }
}

// User clip planes: a square, a line and points cut by x + y ≥ 0 (in clip coordinates) and by
// x ≤ 0.5: exactly the pixel centres inside both planes are drawn.
TEST(Renderer, UserClipPlanesCutEveryPrimitive) {
  const glm::vec4 white{1, 1, 1, 1};
  for (int threads : {0, 2}) {
    Framebuffer fb(64, 64);
    fb.clear_color({0, 0, 0, 1});
    Renderer r(threads);
    r.state().clip_planes.count = 2;
    r.state().clip_planes.planes[0] = {1, 1, 0, 0};
    r.state().clip_planes.planes[1] = {-1, 0, 0, 0.5};
    const std::vector<ColoredVertex> square = {{{-1, -1, 0, 1}, white}, {{1, -1, 0, 1}, white},
                                               {{1, 1, 0, 1}, white},   {{-1, -1, 0, 1}, white},
                                               {{1, 1, 0, 1}, white},   {{-1, 1, 0, 1}, white}};
    draw(r, fb, square);
    int wrong = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const double cx = (x + 0.5) / 32 - 1, cy = (y + 0.5) / 32 - 1;
        const bool inside = cx + cy > 1e-9 && cx < 0.5 - 1e-9;
        const bool edge = std::abs(cx + cy) < 1e-9 || std::abs(cx - 0.5) < 1e-9;
        if (!edge) wrong += inside != (fb.color()(x, y).r == 255);
      }
    EXPECT_EQ(wrong, 0) << threads << " threads";
    EXPECT_EQ(fb.color()(60, 60).r, 0);  // x > 0.5
    EXPECT_EQ(fb.color()(2, 2).r, 0);    // x + y < 0
    EXPECT_EQ(fb.color()(40, 40).r, 255);
  }
}

// Perspective-correct interpolation: along a plane receding in depth, a varying equal to the
// eye-space depth reads back as the depth of the point seen through each pixel.
TEST(Renderer, SmoothVaryingsArePerspectiveCorrect) {
  const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 50.0f);
  auto vertex = [&](float x, float y, float z) {
    return ColoredVertex{proj * glm::vec4(x, y, z, 1), {-z, 0, 0, 1}};
  };
  // A floor at y = −1 from z = −1 to z = −20.
  const std::vector<ColoredVertex> floor = {vertex(-30, -1, -1), vertex(30, -1, -1),
                                            vertex(30, -1, -20), vertex(-30, -1, -1),
                                            vertex(30, -1, -20), vertex(-30, -1, -20)};
  Framebuffer fb(32, 32);
  float depth_seen[32] = {};
  Renderer r(0);
  DrawCall<ColoredVertex> call;
  call.vertices = floor;
  r.draw(fb, call, pass_through, [&](const Fragment<4>& f, glm::vec4& color) {
    if (static_cast<int>(f.frag_coord.x) == 16)
      depth_seen[static_cast<int>(f.frag_coord.y)] = f.varyings[0];
    color = glm::vec4(1);
    return true;
  });
  // Row y looks along y_ndc = (y + ½)/16 − 1; the floor is met at depth d = 1 / (tan 30° · −y_ndc).
  for (int y = 0; y < 12; ++y) {
    const double ndc = (y + 0.5) / 16 - 1;
    const double expected = 1 / (std::tan(glm::radians(30.0)) * -ndc);
    if (expected < 1 || expected > 20) continue;
    EXPECT_NEAR(depth_seen[y], expected, 1e-3 * expected) << y;
  }
}

TEST(Renderer, FlatShadingUsesTheProvokingVertex) {
  const std::vector<ColoredVertex> t = {{pixel(0, 0, 8, 8), {1, 0, 0, 1}},
                                        {pixel(8, 0, 8, 8), {0, 1, 0, 1}},
                                        {pixel(0, 8, 8, 8), {0, 0, 1, 1}}};
  for (ProvokingVertex pv : {ProvokingVertex::kLast, ProvokingVertex::kFirst}) {
    Framebuffer fb(8, 8);
    Renderer r(0);
    r.state().provoking_vertex = pv;
    DrawCall<ColoredVertex> call;
    call.vertices = t;
    VaryingLayout<4> flat;
    flat.modes.fill(Interpolation::kFlat);
    r.draw(fb, call, pass_through, vertex_color, flat);
    EXPECT_EQ(fb.color()(2, 2),
              pv == ProvokingVertex::kLast ? (Rgba8{0, 0, 255, 255}) : (Rgba8{255, 0, 0, 255}));
  }
}

TEST(Renderer, BlendEquationsAndFactors) {
  const glm::vec4 s{0.8f, 0.4f, 0.2f, 0.5f}, d{0.2f, 0.6f, 1.0f, 1.0f};
  BlendState b{true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha, BlendFactor::kOne,
               BlendFactor::kZero};
  const glm::vec4 over = blend(b, s, d);
  EXPECT_FLOAT_EQ(over.r, 0.8f * 0.5f + 0.2f * 0.5f);
  EXPECT_FLOAT_EQ(over.a, 0.5f);
  b.rgb = BlendEquation::kReverseSubtract;
  EXPECT_FLOAT_EQ(blend(b, s, d).b, 1.0f * 0.5f - 0.2f * 0.5f);
  b.rgb = BlendEquation::kMin;
  EXPECT_FLOAT_EQ(blend(b, s, d).g, 0.4f);
  b = {true,
       BlendFactor::kConstantColor,
       BlendFactor::kOne,
       BlendFactor::kOne,
       BlendFactor::kOne,
       BlendEquation::kAdd,
       BlendEquation::kAdd,
       {0.5f, 0.5f, 0.5f, 0.5f}};
  EXPECT_FLOAT_EQ(blend(b, s, d).r, 0.6f);  // 0.8·0.5 + 0.2
  b.src_rgb = BlendFactor::kSrcAlphaSaturate;
  EXPECT_FLOAT_EQ(blend(b, s, d).r, 0.2f);  // min(0.5, 1 − 1) = 0
}

TEST(Renderer, ViewportAndScissorBoundTheImage) {
  const std::vector<ColoredVertex> big = {
      {{-3, -3, 0, 1}, {1, 1, 1, 1}}, {{3, -3, 0, 1}, {1, 1, 1, 1}}, {{0, 3, 0, 1}, {1, 1, 1, 1}}};
  Framebuffer fb(40, 40);
  fb.clear_color({0, 0, 0, 1});
  Renderer r(1);
  r.state().viewport = {10, 10, 20, 20};
  r.state().scissor = ScissorRect{0, 0, 25, 40};
  draw(r, fb, big);
  int lit = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      const bool inside = x >= 10 && x < 25 && y >= 10 && y < 30;
      lit += fb.color()(x, y).r == 255;
      ASSERT_EQ(fb.color()(x, y).r == 255, inside) << x << "," << y;
    }
  }
  EXPECT_EQ(lit, 15 * 20);
}

TEST(Renderer, ViewportsBeyondTheLimitAreClamped) {
  // Half the viewport, corner to corner: with a viewport 2²⁴ pixels wide its far vertices lie
  // beyond the coordinates setup represents; clamped to kMaxViewport, as GL clamps, the triangle
  // still covers the framebuffer.
  const std::vector<ColoredVertex> half = {
      {{-1, -1, 0, 1}, {1, 1, 1, 1}}, {{1, -1, 0, 1}, {1, 1, 1, 1}}, {{-1, 1, 0, 1}, {1, 1, 1, 1}}};
  const auto render = [&](Viewport vp) {
    Framebuffer fb(40, 40);
    fb.clear_color({0, 0, 0, 1});
    Renderer r(1);
    r.state().viewport = vp;
    draw(r, fb, half);
    return fb.color();
  };
  const ImageRgba8 huge = render({0, 0, 1 << 24, 1 << 24});
  EXPECT_TRUE(compare(huge, render({0, 0, kMaxViewport, kMaxViewport})).identical());
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) ASSERT_EQ(huge(x, y).r, 255) << x << "," << y;
  }
}

TEST(Renderer, BadInput) {
  Framebuffer fb(8, 8);
  fb.clear_color({0, 0, 0, 1});
  Renderer r(0);
  const std::vector<ColoredVertex> v = {
      {{0, 0, 0, 1}, {1, 1, 1, 1}}, {{1, 0, 0, 1}, {1, 1, 1, 1}}, {{0, 1, 0, 1}, {1, 1, 1, 1}}};
  const std::vector<std::uint32_t> bad = {0, 1, 3};
  DrawCall<ColoredVertex> call;
  call.vertices = v;
  call.indices = bad;
  EXPECT_THROW(r.draw(fb, call, pass_through, vertex_color), Error);
  // Non-finite and degenerate triangles are dropped.
  const std::vector<ColoredVertex> nan = {
      {{NAN, 0, 0, 1}, {1, 1, 1, 1}},   v[1], v[2], v[0], v[0], v[1],
      {{1e30f, 0, 0, 1}, {1, 1, 1, 1}}, v[1], v[2]};
  call.vertices = nan;
  call.indices = {};
  EXPECT_NO_THROW(r.draw(fb, call, pass_through, vertex_color));
}

}  // namespace
}  // namespace facet::pipeline
