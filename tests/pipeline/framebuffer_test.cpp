// Framebuffer formats and attachments: RGBA32F colour (unclamped, blended in float, no logic
// ops), D24 depth (24-bit precision), several colour attachments, double buffering, rendering
// into an image that a later draw samples, and reading pixels back.
#include "facet/pipeline/framebuffer.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "support/pipeline_draw.hpp"

namespace facet::pipeline {
namespace {

using testing::ColoredVertex;
using testing::draw;
using testing::pixel;

// Two triangles covering the whole w × h framebuffer at depth z, in one colour.
std::vector<ColoredVertex> full_quad(int w, int h, glm::vec4 color, double z = 0) {
  return {{pixel(0, 0, w, h, z), color}, {pixel(w, 0, w, h, z), color},
          {pixel(w, h, w, h, z), color}, {pixel(0, 0, w, h, z), color},
          {pixel(w, h, w, h, z), color}, {pixel(0, h, w, h, z), color}};
}

TEST(Framebuffer, FloatColourKeepsValuesOutsideZeroToOne) {
  Framebuffer fb(8, 8, FramebufferFormat{.colors = {ColorFormat::kRgba32F}});
  fb.clear_color({-1, 0, 0, 0});
  Renderer r(0);
  draw(r, fb, full_quad(8, 8, {2.5f, -0.25f, 0.125f, 1}));
  EXPECT_EQ(fb.color_f32()(3, 3), glm::vec4(2.5f, -0.25f, 0.125f, 1));
  // Additive blending accumulates past 1 (an RGBA8 buffer would stop at 1).
  r.state().blend = {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
                     BlendFactor::kOne};
  draw(r, fb, full_quad(8, 8, {2.5f, -0.25f, 0.125f, 1}));
  EXPECT_EQ(fb.color_f32()(3, 3), glm::vec4(5, -0.5f, 0.25f, 2));
  // Logic ops do not apply to float buffers; the colour mask does.
  r.state().blend = {};
  r.state().logic_op = LogicOp::kXor;
  r.state().color_mask = {true, false, true, true};
  draw(r, fb, full_quad(8, 8, {7, 7, 7, 7}));
  EXPECT_EQ(fb.color_f32()(3, 3), glm::vec4(7, -0.5f, 7, 7));
  // Read back as 8 bits, clamped.
  EXPECT_EQ(fb.read_pixels(3, 3, 1, 1)(0, 0), (Rgba8{255, 0, 255, 255}));
  EXPECT_THROW(fb.color(), Error);  // not RGBA8
}

TEST(Framebuffer, FixedPointBlendingClampsTheSource) {
  Framebuffer fb(4, 4);
  fb.clear_color({0.5f, 0.5f, 0.5f, 1});
  Renderer r(0);
  // ONE, ONE_MINUS_SRC_ALPHA with alpha 2: GL clamps the source to 1 first, so the destination
  // drops out instead of going negative.
  r.state().blend = {true, BlendFactor::kOne, BlendFactor::kOneMinusSrcAlpha, BlendFactor::kOne,
                     BlendFactor::kZero};
  draw(r, fb, full_quad(4, 4, {0.25f, 0.25f, 0.25f, 2}));
  EXPECT_EQ(fb.color()(1, 1), (Rgba8{64, 64, 64, 255}));
}

TEST(Framebuffer, D24StoresTwentyFourBitDepths) {
  EXPECT_EQ(store_depth(true, 0), 0);
  EXPECT_EQ(store_depth(true, 1), 1);
  EXPECT_EQ(store_depth(true, 2), 1);  // clamped
  EXPECT_FLOAT_EQ(store_depth(true, 0.5f), static_cast<float>(8388608.0 / 16777215.0));
  // Distinct steps stay distinct and ordered.
  for (int k : {1, 2, 1000, 8388607, 16777214}) {
    EXPECT_LT(store_depth(true, static_cast<float>(k / 16777215.0)),
              store_depth(true, static_cast<float>((k + 1) / 16777215.0)));
  }
  // Two depths 10⁻⁸ apart near 0.001: one 24-bit value, but two floats.
  for (DepthFormat format : {DepthFormat::kD24, DepthFormat::kD32F}) {
    Framebuffer fb(4, 4, FramebufferFormat{.depth = format});
    fb.clear_color({0, 0, 0, 1});
    Renderer r(0);
    r.state().depth_test = true;
    // Window depth = (z + 1) / 2 with the default depth range.
    draw(r, fb, full_quad(4, 4, {1, 0, 0, 1}, 2 * 0.001 - 1));
    r.state().depth_func = CompareFunc::kEqual;
    draw(r, fb, full_quad(4, 4, {0, 1, 0, 1}, 2 * (0.001 + 1e-8) - 1));
    const Rgba8 expected =
        format == DepthFormat::kD24 ? Rgba8{0, 255, 0, 255} : Rgba8{255, 0, 0, 255};
    EXPECT_EQ(fb.color()(2, 2), expected) << (format == DepthFormat::kD24 ? "D24" : "D32F");
  }
  Framebuffer fb(2, 2, FramebufferFormat{.depth = DepthFormat::kD24});
  fb.clear_depth(0.3f);
  EXPECT_EQ(fb.depth()(0, 0), store_depth(true, 0.3f));
}

// D24's rounding as its definition states it, in doubles: k = ⌊c · (2²⁴ − 1) + ½⌋ (the product
// exact in a double), then the float nearest k / (2²⁴ − 1).
float d24_in_doubles(float z) {
  constexpr double kMax = (1 << 24) - 1;
  const double c = z > 0 ? (z < 1 ? static_cast<double>(z) : 1.0) : 0.0;
  return static_cast<float>(std::floor(c * kMax + 0.5) / kMax);
}

TEST(Framebuffer, D24RoundingInFloatsIsTheExactOne) {
  // A spread of bit patterns (every sign, NaNs, infinities, denormals), and the floats either
  // side of the halfway points between steps, where rounding decides.
  for (std::uint64_t b = 0; b <= 0xFFFFFFFFu; b += 509) {
    const float z = std::bit_cast<float>(static_cast<std::uint32_t>(b));
    ASSERT_EQ(std::bit_cast<std::uint32_t>(store_depth(true, z)),
              std::bit_cast<std::uint32_t>(d24_in_doubles(z)))
        << std::hexfloat << z;
  }
  for (int k = 0; k < (1 << 24) - 1; k += 1021) {
    const auto half = static_cast<float>((k + 0.5) / 16777215.0);
    for (float z : {std::nextafter(half, 0.0f), half, std::nextafter(half, 2.0f)})
      ASSERT_EQ(store_depth(true, z), d24_in_doubles(z)) << std::hexfloat << z;
  }
}

// (Eight lanes only inside AVX2 code, where their helpers are compiled: lanes.hpp.)
FACET_TARGET_AVX2 std::array<float, 8> d24_lanes(const std::array<float, 8>& z) {
  simd::F8 v;
  for (int l = 0; l < 8; ++l) v[l] = z[static_cast<std::size_t>(l)];
  const simd::F8 s = store_depth24(v);
  std::array<float, 8> out{};
  for (int l = 0; l < 8; ++l) out[static_cast<std::size_t>(l)] = s[l];
  return out;
}

TEST(Framebuffer, D24RoundingOfLanesIsTheScalarOne) {
  // (Eight lanes round by another chain of operations: every 127th bit pattern from 0 to 1.)
  if (simd::avx2()) {
    std::array<float, 8> batch{};
    for (std::uint32_t b = 0, n = 0; b <= 0x3F800000u; b += 127, ++n) {
      batch[n % 8] = std::bit_cast<float>(b);
      if (n % 8 != 7) continue;
      const std::array<float, 8> s = d24_lanes(batch);
      for (std::size_t l = 0; l < 8; ++l)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(s[l]),
                  std::bit_cast<std::uint32_t>(store_depth(true, batch[l])))
            << std::hexfloat << batch[l];
    }
  }
  std::array<float, 8> z8{};
  simd::F4 z4{};
  for (int i = 0; i < 100000; ++i) {
    const float z = i % 997 == 0 ? std::nanf("") : static_cast<float>(i) * 1.3e-5f - 0.1f;
    z8[static_cast<std::size_t>(i % 8)] = z;
    z4[i % 4] = z;
    if (i % 8 == 7 && simd::avx2()) {
      const std::array<float, 8> s = d24_lanes(z8);
      for (std::size_t l = 0; l < 8; ++l)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(s[l]),
                  std::bit_cast<std::uint32_t>(store_depth(true, z8[l])))
            << z8[l];
    }
    if (i % 4 == 3) {
      const simd::F4 s = store_depth24(z4);
      for (int l = 0; l < 4; ++l)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(s[l]),
                  std::bit_cast<std::uint32_t>(store_depth(true, z4[l])))
            << z4[l];
    }
  }
}

TEST(Framebuffer, SeveralColourAttachments) {
  Framebuffer fb(8, 8,
                 FramebufferFormat{
                     .colors = {ColorFormat::kRgba8, ColorFormat::kRgba32F, ColorFormat::kRgba8}});
  EXPECT_EQ(fb.color_attachments(), 3);
  fb.clear_color({0, 0, 0, 0});
  Renderer r(1);
  // One output per attachment; the third gets none and keeps its clear colour.
  DrawCall<ColoredVertex> call;
  const auto quad = full_quad(8, 8, {0.2f, 0.4f, 0.6f, 1});
  call.vertices = quad;
  r.draw(fb, call, &testing::pass_through, [](const Fragment<4>& f, FragmentColors<2>& out) {
    out[0] = {f.varyings[0], f.varyings[1], f.varyings[2], 1};
    out[1] = {f.frag_coord.x, f.frag_coord.y, 10, 1};
    return true;
  });
  EXPECT_EQ(fb.color(0)(5, 2), (Rgba8{51, 102, 153, 255}));
  EXPECT_EQ(fb.color_f32(1)(5, 2), glm::vec4(5.5f, 2.5f, 10, 1));
  EXPECT_EQ(fb.color(2)(5, 2), (Rgba8{0, 0, 0, 0}));
  // One colour goes to every attachment (gl_FragColor).
  draw(r, fb, full_quad(8, 8, {1, 0.5f, 0, 1}));
  EXPECT_EQ(fb.color(0)(1, 1), (Rgba8{255, 128, 0, 255}));
  EXPECT_EQ(fb.color_f32(1)(1, 1), glm::vec4(1, 0.5f, 0, 1));
  EXPECT_EQ(fb.color(2)(1, 1), (Rgba8{255, 128, 0, 255}));
  // And multisampled, resolved per attachment.
  Framebuffer ms(
      4, 4,
      FramebufferFormat{.colors = {ColorFormat::kRgba8, ColorFormat::kRgba32F}, .samples = 4});
  ms.clear_color({0, 0, 0, 0});
  draw(r, ms, full_quad(4, 4, {1, 0.5f, 0, 1}));
  ms.resolve();
  EXPECT_EQ(ms.color(0)(1, 1), (Rgba8{255, 128, 0, 255}));
  EXPECT_EQ(ms.color_f32(1)(1, 1), glm::vec4(1, 0.5f, 0, 1));
  EXPECT_THROW(Framebuffer(4, 4, FramebufferFormat{.colors = std::vector<ColorFormat>(9)}), Error);
  EXPECT_THROW(fb.color(3), Error);
}

TEST(Framebuffer, DoubleBufferingPresentsOnSwap) {
  Framebuffer fb(4, 4, FramebufferFormat{.double_buffered = true});
  Renderer r(0);
  fb.clear_color({1, 0, 0, 1});
  EXPECT_EQ(fb.front()(0, 0), (Rgba8{0, 0, 0, 0}));  // nothing presented yet
  fb.swap_buffers();
  EXPECT_EQ(fb.front()(0, 0), (Rgba8{255, 0, 0, 255}));
  // The next frame is drawn out of sight.
  r.clear(fb, {.color = glm::vec4(0, 0, 1, 1)});
  draw(r, fb, full_quad(4, 4, {0, 1, 0, 1}));
  EXPECT_EQ(fb.front()(2, 2), (Rgba8{255, 0, 0, 255}));
  fb.swap_buffers();
  EXPECT_EQ(fb.front()(2, 2), (Rgba8{0, 255, 0, 255}));
  Framebuffer single(4, 4);
  EXPECT_THROW(single.swap_buffers(), Error);
  EXPECT_THROW(single.front(), Error);
}

TEST(Framebuffer, RenderToTextureThenSampleIt) {
  // Pass 1 draws a 2 × 2 checker of colours into an image the caller owns.
  auto texture = std::make_shared<ImageRgba8>(16, 16);
  Framebuffer target(16, 16);
  target.attach_color(0, texture);
  Renderer r(1);
  target.clear_color({0, 0, 0, 1});
  draw(r, target,
       {{pixel(0, 0, 16, 16), {1, 0, 0, 1}},
        {pixel(8, 0, 16, 16), {1, 0, 0, 1}},
        {pixel(8, 8, 16, 16), {1, 0, 0, 1}},
        {pixel(0, 0, 16, 16), {1, 0, 0, 1}},
        {pixel(8, 8, 16, 16), {1, 0, 0, 1}},
        {pixel(0, 8, 16, 16), {1, 0, 0, 1}}});
  EXPECT_EQ((*texture)(3, 3), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ((*texture)(12, 12), (Rgba8{0, 0, 0, 255}));
  // Pass 2 maps it, magnified 4×, onto a 64 × 64 framebuffer: texel (⌊x/4⌋, ⌊y/4⌋).
  Framebuffer screen(64, 64);
  const auto quad = full_quad(64, 64, {0, 0, 0, 1});
  DrawCall<ColoredVertex> call;
  call.vertices = quad;
  std::shared_ptr<const ImageRgba8> sampled = texture;
  r.draw(screen, call, &testing::pass_through, [sampled](const Fragment<4>& f, glm::vec4& c) {
    const int s = static_cast<int>(f.frag_coord.x) / 4, t = static_cast<int>(f.frag_coord.y) / 4;
    c = to_vec4((*sampled)(s, t));
    return true;
  });
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x)
      ASSERT_EQ(screen.color()(x, y), (*texture)(x / 4, y / 4)) << x << ", " << y;
  }
  EXPECT_THROW(target.attach_color(0, std::make_shared<ImageRgba8>(8, 16)), Error);
  // A multisampled framebuffer resolves into its attached image.
  auto resolved = std::make_shared<ImageRgbaF32>(4, 4);
  Framebuffer ms(4, 4, 8);
  ms.attach_color(0, resolved);
  EXPECT_EQ(ms.color_format(0), ColorFormat::kRgba32F);
  draw(r, ms,
       {{pixel(0, 0, 4, 4), {1, 1, 1, 1}},
        {pixel(4, 0, 4, 4), {1, 1, 1, 1}},
        {pixel(0, 4, 4, 4), {1, 1, 1, 1}}});
  ms.resolve();
  EXPECT_EQ((*resolved)(0, 0), glm::vec4(1));
  EXPECT_EQ((*resolved)(3, 3), glm::vec4(0));
  // On the diagonal pixels, part of the samples.
  EXPECT_GT((*resolved)(1, 2).r, 0);
  EXPECT_LT((*resolved)(1, 2).r, 1);
}

TEST(Framebuffer, ReadPixels) {
  Framebuffer fb(8, 6);
  fb.clear_color({0, 0, 0, 1});
  fb.clear_depth(0.25f);
  fb.clear_stencil(9);
  fb.color()(5, 4) = {10, 20, 30, 40};
  const ImageRgba8 block = fb.read_pixels(4, 3, 3, 2);
  ASSERT_EQ(block.width(), 3);
  ASSERT_EQ(block.height(), 2);
  EXPECT_EQ(block(1, 1), (Rgba8{10, 20, 30, 40}));
  EXPECT_EQ(block(0, 0), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(fb.read_pixels_f32(5, 4, 1, 1)(0, 0), to_vec4({10, 20, 30, 40}));
  EXPECT_EQ(fb.read_depth(0, 0, 8, 6)(7, 5), 0.25f);
  EXPECT_EQ(fb.read_stencil(2, 2, 1, 1)(0, 0), 9);
  EXPECT_TRUE(fb.read_pixels(8, 6, 0, 0).empty());
  EXPECT_THROW(fb.read_pixels(6, 0, 3, 1), Error);
  EXPECT_THROW(fb.read_pixels(-1, 0, 1, 1), Error);
  EXPECT_THROW(fb.read_depth(0, 5, 1, 2), Error);
  // Multisampled: the average of the samples, before any resolve().
  Framebuffer ms(4, 4, 4);
  ms.clear_color({0, 0, 0, 0});
  ms.color_sample(0)(1, 1) = {255, 0, 0, 255};
  ms.color_sample(1)(1, 1) = {255, 0, 0, 255};
  EXPECT_EQ(ms.read_pixels(1, 1, 1, 1)(0, 0), (Rgba8{128, 0, 0, 128}));
  EXPECT_EQ(ms.color()(1, 1), (Rgba8{0, 0, 0, 0}));
}

}  // namespace
}  // namespace facet::pipeline
