// Texturing against Mesa's llvmpipe (OSMesa, GL's fixed-function texturing) on the same
// triangles, the same texture levels and the same sampler state. Tolerances, per channel over
// the covered pixels:
//   - NEAREST (and NEAREST_MIPMAP_NEAREST) identical on ≥ 99.5%: the rest are pixels whose
//     coordinate falls within rounding of a texel boundary, where a single flipped texel shows;
//   - LINEAR within 1/255 on ≥ 99.5% (llvmpipe filters 8-bit textures with 8-bit weights,
//     Facet in float); trilinear within 2/255 on ≥ 99.5%, with llvmpipe's logarithm for λ
//     (Sampler::lod_log2) and its switch-over point (mag NEAREST with NEAREST_MIPMAP_*, where
//     GL 1.x's c is 0 too).
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/texture_environment.hpp"
#include "reference/osmesa_reference.hpp"

namespace facet::pipeline {
namespace {

using reference::OsmesaTexturedVertex;
using F = TextureFilter;
using W = TextureWrap;

constexpr int kWidth = 160, kHeight = 120;

ImageRgba8 facet_textured(const std::vector<OsmesaTexturedVertex>& v, const TextureUnit& unit) {
  Framebuffer fb(kWidth, kHeight, FramebufferFormat{.depth = DepthFormat::kD24});
  fb.clear_color({0, 0, 0, 0});
  Renderer r(2);
  DrawCall<OsmesaTexturedVertex> call;
  call.vertices = v;
  VaryingLayout<8> layout;
  layout.derivatives = true;
  r.draw(
      fb, call,
      [](const OsmesaTexturedVertex& p) {
        ShadedVertex<8> out;
        out.position = p.position;
        out.varyings = {p.texcoord.s, p.texcoord.t, p.texcoord.p, p.texcoord.q,
                        p.color.r,    p.color.g,    p.color.b,    p.color.a};
        return out;
      },
      [&unit](const Fragment<8>& f, glm::vec4& color) {
        const auto& a = f.varyings;
        const glm::vec4 strq{a[0], a[1], a[2], a[3]}, cf{a[4], a[5], a[6], a[7]};
        color = apply_texture_unit(unit, cf, strq, {f.ddx[0], f.ddx[1], f.ddx[2], f.ddx[3]},
                                   {f.ddy[0], f.ddy[1], f.ddy[2], f.ddy[3]});
        return true;
      },
      layout);
  return std::move(fb.color());
}

struct Agreement {
  int covered = 0, equal = 0, within1 = 0, within2 = 0;
  double fraction(int n) const { return covered ? static_cast<double>(n) / covered : 0; }
};

std::ostream& operator<<(std::ostream& os, const Agreement& a) {
  return os << a.covered << " covered, " << a.fraction(a.equal) << " equal, "
            << a.fraction(a.within1) << " within 1, " << a.fraction(a.within2) << " within 2";
}

// Both renderers on the same draw; pixels either one covers count.
Agreement agreement(const std::vector<OsmesaTexturedVertex>& v, const TextureUnit& unit) {
  const reference::OsmesaTexturing mesa{unit.texture, unit.sampler, unit.function, unit.env_color};
  const ImageRgba8 want = reference::osmesa_textured(kWidth, kHeight, v, mesa, {0, 0, 0, 0});
  const ImageRgba8 got = facet_textured(v, unit);
  Agreement a;
  const Rgba8 clear{0, 0, 0, 0};
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Rgba8 p = got.at(x, y), q = want.at(x, y);
      if (p == clear && q == clear) continue;
      ++a.covered;
      const int m = std::max(
          {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
      a.equal += m == 0;
      a.within1 += m <= 1;
      a.within2 += m <= 2;
    }
  return a;
}

std::vector<std::uint8_t> random_bytes(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> data(n);
  for (auto& b : data) b = static_cast<std::uint8_t>(byte(rng));
  return data;
}

Texture random_texture(int w, int h, std::uint32_t seed,
                       TextureFormat format = TextureFormat::kRgba8) {
  Texture t(TextureTarget::k2d, format);
  const auto data = random_bytes(
      static_cast<std::size_t>(w) * h * static_cast<std::size_t>(channels_of(format)), seed);
  t.set_image(0, w, h, 1, std::span<const std::uint8_t>(data));
  return t;
}

// A floor receding from the eye (minified ever more towards the horizon): x, z in [−4, 4] ×
// [−30, 2] at y = −1, turned 20° about y, the texture repeated `repeats` times across.
std::vector<OsmesaTexturedVertex> floor_quad(float repeats) {
  const glm::mat4 mvp =
      glm::perspective(glm::radians(60.0f), static_cast<float>(kWidth) / kHeight, 0.5f, 50.0f) *
      glm::rotate(glm::mat4(1), glm::radians(20.0f), glm::vec3(0, 1, 0));
  auto vertex = [&](float x, float z, float s, float t) {
    return OsmesaTexturedVertex{mvp * glm::vec4(x, -1, z, 1), {s, t, 0, 1}, {1, 1, 1, 1}};
  };
  const auto a = vertex(-4, 2, 0, 0), b = vertex(4, 2, repeats, 0),
             c = vertex(4, -30, repeats, 4 * repeats), d = vertex(-4, -30, 0, 4 * repeats);
  return {a, b, c, a, c, d};
}

// A wall tilted away in perspective, magnified, with coordinates from s0 to s1 (past [0, 1] to
// show the wraps) and a colour per corner.
std::vector<OsmesaTexturedVertex> wall_quad(float s0, float s1, glm::vec4 r = {0, 0, 0, 1}) {
  const glm::mat4 mvp =
      glm::perspective(glm::radians(50.0f), static_cast<float>(kWidth) / kHeight, 0.5f, 50.0f) *
      glm::translate(glm::mat4(1), {0, 0, -3}) *
      glm::rotate(glm::mat4(1), glm::radians(35.0f), glm::vec3(0.3f, 1, 0));
  auto vertex = [&](float x, float y, float s, float t, glm::vec4 c) {
    return OsmesaTexturedVertex{mvp * glm::vec4(x, y, 0, 1), {s, t, r.z, r.w}, c};
  };
  const auto a = vertex(-1.2f, -1, s0, s0, {1, 0.8f, 0.6f, 1}),
             b = vertex(1.2f, -1, s1, s0, {0.4f, 1, 1, 0.7f}),
             c = vertex(1.2f, 1, s1, s1, {1, 1, 0.2f, 1}),
             d = vertex(-1.2f, 1, s0, s1, {0.6f, 0.5f, 1, 0.9f});
  return {a, b, c, a, c, d};
}

TEST(TextureParity, NearestAndLinearInEveryWrapMode) {
  const Texture t = random_texture(16, 12, 1);
  for (W wrap : {W::kRepeat, W::kMirroredRepeat, W::kClampToEdge, W::kClampToBorder})
    for (F filter : {F::kNearest, F::kLinear}) {
      TextureUnit unit;
      unit.texture = &t;
      unit.sampler.min_filter = unit.sampler.mag_filter = filter;
      unit.sampler.wrap_s = unit.sampler.wrap_t = wrap;
      unit.sampler.border_color = {0.2f, 0.6f, 1.0f, 0.4f};
      const Agreement a = agreement(wall_quad(-1.3f, 2.2f), unit);
      SCOPED_TRACE(::testing::Message() << "wrap " << static_cast<int>(wrap) << " filter "
                                        << static_cast<int>(filter) << ": " << a);
      EXPECT_GT(a.covered, 4000);
      if (filter == F::kNearest)
        EXPECT_GE(a.fraction(a.equal), 0.995);
      else
        EXPECT_GE(a.fraction(a.within1), 0.995);
    }
}

TEST(TextureParity, MipmapFiltersOnARecedingFloor) {
  Texture t = random_texture(64, 64, 3);
  t.generate_mipmaps();
  for (F min : {F::kNearestMipmapNearest, F::kLinearMipmapNearest, F::kNearestMipmapLinear,
                F::kLinearMipmapLinear}) {
    TextureUnit unit;
    unit.texture = &t;
    unit.sampler.min_filter = min;
    const bool nearest = min == F::kNearestMipmapNearest || min == F::kNearestMipmapLinear;
    unit.sampler.mag_filter = nearest ? F::kNearest : F::kLinear;
    unit.sampler.lod_log2 = LodLog2::kPiecewiseLinear;
    const Agreement a = agreement(floor_quad(2), unit);
    SCOPED_TRACE(::testing::Message() << "min filter " << static_cast<int>(min) << ": " << a);
    EXPECT_GT(a.covered, 7000);
    switch (min) {
      case F::kNearestMipmapNearest:
        EXPECT_GE(a.fraction(a.equal), 0.995);
        break;
      case F::kLinearMipmapNearest:
        EXPECT_GE(a.fraction(a.within1), 0.995);
        break;
      default:
        EXPECT_GE(a.fraction(a.within2), 0.995);
    }
  }
}

TEST(TextureParity, LodBiasAndLevelClamps) {
  Texture t = random_texture(64, 64, 5);
  t.generate_mipmaps();
  TextureUnit unit;
  unit.texture = &t;
  unit.sampler.min_filter = F::kLinearMipmapLinear;
  unit.sampler.lod_log2 = LodLog2::kPiecewiseLinear;
  unit.sampler.lod_bias = 0.75f;
  unit.sampler.min_lod = 0.5f;
  unit.sampler.max_lod = 3.25f;
  unit.sampler.base_level = 1;
  unit.sampler.max_level = 4;
  const Agreement a = agreement(floor_quad(2), unit);
  EXPECT_GE(a.fraction(a.within2), 0.995) << a;
}

TEST(TextureParity, EveryFormatAndTextureFunction) {
  using TF = TextureFunction;
  for (TextureFormat format : {TextureFormat::kRgba8, TextureFormat::kRgb8, TextureFormat::kL8,
                               TextureFormat::kLa8, TextureFormat::kRgba32f}) {
    Texture t = format == TextureFormat::kRgba32f ? Texture(TextureTarget::k2d, format)
                                                  : random_texture(8, 8, 7, format);
    if (format == TextureFormat::kRgba32f) {
      std::vector<float> data(8 * 8 * 4);
      std::mt19937 rng(9);
      std::uniform_real_distribution<float> u(0, 1);
      for (float& v : data) v = u(rng);
      t.set_image(0, 8, 8, 1, std::span<const float>(data));
    }
    for (TF function : {TF::kModulate, TF::kDecal, TF::kBlend, TF::kReplace, TF::kAdd}) {
      const bool luminance = format == TextureFormat::kL8 || format == TextureFormat::kLa8;
      if (function == TF::kDecal && luminance) continue;  // undefined in GL
      TextureUnit unit;
      unit.texture = &t;
      unit.sampler.min_filter = unit.sampler.mag_filter = F::kNearest;
      unit.function = function;
      unit.env_color = {0.9f, 0.3f, 0.5f, 0.6f};
      const Agreement a = agreement(wall_quad(0, 1), unit);
      // Colours from the vertices differ by rounding between the two (±1).
      EXPECT_GE(a.fraction(a.within1), 0.995)
          << "format " << static_cast<int>(format) << " function " << static_cast<int>(function)
          << ": " << a;
    }
  }
}

TEST(TextureParity, ProjectiveCoordinates) {
  // q varies across the quad: GL divides s, t by q per fragment.
  const Texture t = random_texture(16, 16, 11);
  auto quad = wall_quad(0, 1);
  const float q[] = {1, 2.5f, 0.7f, 1, 0.7f, 1.6f};
  for (std::size_t i = 0; i < quad.size(); ++i) {
    quad[i].texcoord.s *= q[i];
    quad[i].texcoord.t *= q[i];
    quad[i].texcoord.q = q[i];
  }
  TextureUnit unit;
  unit.texture = &t;
  unit.sampler.min_filter = unit.sampler.mag_filter = F::kNearest;
  unit.function = TextureFunction::kReplace;
  const Agreement a = agreement(quad, unit);
  EXPECT_GE(a.fraction(a.equal), 0.995) << a;
}

TEST(TextureParity, OneAndThreeDimensionalTextures) {
  const auto row = random_bytes(32 * 4, 13);
  Texture line(TextureTarget::k1d, TextureFormat::kRgba8);
  line.set_image(0, 32, 1, 1, std::span<const std::uint8_t>(row));
  const auto cells = random_bytes(8 * 8 * 8 * 4, 17);
  Texture volume(TextureTarget::k3d, TextureFormat::kRgba8);
  volume.set_image(0, 8, 8, 8, std::span<const std::uint8_t>(cells));
  for (const Texture* t : {&line, &volume})
    for (F filter : {F::kNearest, F::kLinear}) {
      TextureUnit unit;
      unit.texture = t;
      unit.sampler.min_filter = unit.sampler.mag_filter = filter;
      unit.function = TextureFunction::kReplace;
      const Agreement a = agreement(wall_quad(-0.2f, 1.2f, {0, 0, 0.4f, 1}), unit);
      SCOPED_TRACE(::testing::Message() << "target " << static_cast<int>(t->target()) << " filter "
                                        << static_cast<int>(filter) << ": " << a);
      EXPECT_GE(a.fraction(filter == F::kNearest ? a.equal : a.within1), 0.995);
    }
}

TEST(TextureParity, CubeMapFacesAndOrientation) {
  // Directions from the eye through a quad spanning +Z, ±X and ±Y faces: any face picked or
  // oriented differently would show as a whole region of other texels.
  Texture cube(TextureTarget::kCubeMap, TextureFormat::kRgba8);
  for (int f = 0; f < kCubeFaces; ++f) {
    const auto data = random_bytes(8 * 8 * 4, 100 + static_cast<std::uint32_t>(f));
    cube.set_image(0, 8, 8, 1, std::span<const std::uint8_t>(data), static_cast<CubeFace>(f));
  }
  auto v = [](float x, float y, glm::vec3 r) {
    return OsmesaTexturedVertex{{x, y, 0, 1}, {r, 1}, {1, 1, 1, 1}};
  };
  const auto a = v(-1, -1, {-1.6f, -1.4f, 1}), b = v(1, -1, {1.7f, -1.3f, 1}),
             c = v(1, 1, {1.5f, 1.6f, 1}), d = v(-1, 1, {-1.4f, 1.8f, 1});
  const std::vector<OsmesaTexturedVertex> quad{a, b, c, a, c, d};
  for (F filter : {F::kNearest, F::kLinear}) {
    TextureUnit unit;
    unit.texture = &cube;
    unit.sampler.min_filter = unit.sampler.mag_filter = filter;
    unit.sampler.wrap_s = unit.sampler.wrap_t = W::kClampToEdge;
    unit.function = TextureFunction::kReplace;
    const Agreement agree = agreement(quad, unit);
    EXPECT_GE(agree.fraction(filter == F::kNearest ? agree.equal : agree.within1), 0.995)
        << "filter " << static_cast<int>(filter) << ": " << agree;
  }
}

// Facet's levels are the box mean rounded once (texture_test.cpp); llvmpipe generates each level
// from its previous one by a bilinear blit that rounds after each of its two lerps. So each of
// Mesa's levels is held to Facet's box filter applied to Mesa's level above it: within 1/255
// (the second rounding), and equal on at least half the channels (about 60% are).
TEST(TextureParity, GeneratedMipmapsAgreeWithMesasWithinItsRounding) {
  for (auto [w, h] : {std::pair{64, 64}, std::pair{32, 8}, std::pair{1, 16}}) {
    Texture t = random_texture(w, h, 19);
    const auto mesa = reference::osmesa_generated_mipmaps(t);
    ASSERT_EQ(static_cast<int>(mesa.size()), t.full_chain_length());
    for (std::size_t k = 1; k < mesa.size(); ++k) {
      const TextureLevel& above = mesa[k - 1];
      Texture one(TextureTarget::k2d, TextureFormat::kRgba8);
      one.set_image(0, above.width, above.height, 1,
                    std::span<const float>(&above.texels[0][0], above.texels.size() * 4));
      one.generate_mipmaps();
      const TextureLevel& ours = one.level(1);
      const TextureLevel& theirs = mesa[k];
      ASSERT_EQ(ours.width, theirs.width);
      ASSERT_EQ(ours.height, theirs.height);
      float worst = 0;
      int equal = 0;
      for (std::size_t i = 0; i < ours.texels.size(); ++i)
        for (int c = 0; c < 4; ++c) {
          const float d = std::abs(ours.texels[i][c] - theirs.texels[i][c]) * 255;
          worst = std::max(worst, d);
          equal += d < 0.01f;
        }
      EXPECT_LE(worst, 1.001f) << w << "x" << h << " level " << k;
      EXPECT_GE(equal, static_cast<int>(ours.texels.size() * 4 / 2))
          << w << "x" << h << " level " << k;
    }
  }
}

}  // namespace
}  // namespace facet::pipeline
