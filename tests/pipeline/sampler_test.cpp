// Sampling: wrap modes, NEAREST and LINEAR, the level of detail and the mipmap filters, with
// answers worked by hand from GL's rules (GL 3.0 §3.9.7–3.9.9).
#include "facet/pipeline/sampler.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet::pipeline {
namespace {

// A 1D RGBA32F texture whose texel i is (i, 0, 0, 1).
Texture ramp(int n) {
  std::vector<float> data;
  for (int i = 0; i < n; ++i) data.insert(data.end(), {static_cast<float>(i), 0, 0, 1});
  Texture t(TextureTarget::k1d, TextureFormat::kRgba32f);
  t.set_image(0, n, 1, 1, std::span<const float>(data));
  return t;
}

float at(const Texture& t, const Sampler& s, float coord) {
  return texture_lod(t, s, {coord, 0, 0}, 0).r;
}

Sampler with(TextureFilter filter, TextureWrap wrap) {
  Sampler s;
  s.min_filter = s.mag_filter = filter;
  s.wrap_s = s.wrap_t = s.wrap_r = wrap;
  s.border_color = {-1, -1, -1, -1};
  return s;
}

TEST(Sampler, NearestTakesTheTexelUnderTheCoordinate) {
  const Texture t = ramp(4);
  const Sampler s = with(TextureFilter::kNearest, TextureWrap::kRepeat);
  EXPECT_EQ(at(t, s, 0.1f), 0);   // u = 0.4
  EXPECT_EQ(at(t, s, 0.3f), 1);   // u = 1.2
  EXPECT_EQ(at(t, s, 0.99f), 3);  // u = 3.96
}

TEST(Sampler, EveryWrapModeOutsideTheTexture) {
  const Texture t = ramp(4);
  struct Case {
    TextureWrap wrap;
    float below, above, far;  // s = −0.1 (u = −0.4), s = 1.1 (u = 4.4), s = 1.6 (u = 6.4)
  };
  const Case cases[] = {
      {TextureWrap::kRepeat, 3, 0, 2},
      {TextureWrap::kMirroredRepeat, 0, 3, 1},  // 1.6 mirrors to 0.4: u = 1.6
      {TextureWrap::kClampToEdge, 0, 3, 3},
      {TextureWrap::kClampToBorder, -1, -1, -1},
  };
  for (const Case& c : cases) {
    const Sampler s = with(TextureFilter::kNearest, c.wrap);
    EXPECT_EQ(at(t, s, -0.1f), c.below) << static_cast<int>(c.wrap);
    EXPECT_EQ(at(t, s, 1.1f), c.above) << static_cast<int>(c.wrap);
    EXPECT_EQ(at(t, s, 1.6f), c.far) << static_cast<int>(c.wrap);
  }
}

// GL_CLAMP clamps the coordinate to [0, 1]: NEAREST stays on the edge texels, LINEAR blends
// them half and half with the border at s ≤ 0 and s ≥ 1 (GL 1.5 §3.8.8).
TEST(Sampler, ClampBlendsTheEdgeWithTheBorder) {
  const Texture t = ramp(4);
  const Sampler nearest = with(TextureFilter::kNearest, TextureWrap::kClamp);
  EXPECT_EQ(at(t, nearest, -3.0f), 0);
  EXPECT_EQ(at(t, nearest, 1.0f), 3);
  EXPECT_EQ(at(t, nearest, 7.0f), 3);
  const Sampler linear = with(TextureFilter::kLinear, TextureWrap::kClamp);
  EXPECT_FLOAT_EQ(at(t, linear, -3.0f), 0.5f * -1 + 0.5f * 0);  // texel 0 and the border
  EXPECT_FLOAT_EQ(at(t, linear, 0.0f), -0.5f);
  EXPECT_FLOAT_EQ(at(t, linear, 2.0f), 0.5f * 3 + 0.5f * -1);
  EXPECT_FLOAT_EQ(at(t, linear, 0.5f), 1.5f);  // inside, as CLAMP_TO_EDGE
  // 2D, through the 2D path.
  std::vector<float> data(4 * 4 * 4, 1.0f);
  Texture square(TextureTarget::k2d, TextureFormat::kRgba32f);
  square.set_image(0, 4, 4, 1, std::span<const float>(data));
  EXPECT_FLOAT_EQ(texture_lod(square, linear, {-1, 0.5f, 0}, 0).r, 0.0f);   // ½ · 1 + ½ · −1
  EXPECT_FLOAT_EQ(texture_lod(square, linear, {-1, 2.0f, 0}, 0).r, -0.5f);  // ¼ · 1 + ¾ · −1
  EXPECT_FLOAT_EQ(texture_lod(square, nearest, {-1, 2.0f, 0}, 0).r, 1.0f);
}

TEST(Sampler, LinearBlendsTheTwoNearestTexelCentres) {
  const Texture t = ramp(4);
  const Sampler s = with(TextureFilter::kLinear, TextureWrap::kClampToEdge);
  EXPECT_EQ(at(t, s, 0.375f), 1);       // u = 1.5: texel 1's centre
  EXPECT_EQ(at(t, s, 0.5f), 1.5f);      // halfway between 1 and 2
  EXPECT_EQ(at(t, s, 0.5625f), 1.75f);  // u = 2.25
  EXPECT_EQ(at(t, s, 0.0f), 0);         // clamped: texel 0 twice
  // At s = 0 the left neighbour is the border (or the far side when repeating).
  EXPECT_EQ(at(t, with(TextureFilter::kLinear, TextureWrap::kClampToBorder), 0.0f), -0.5f);
  EXPECT_EQ(at(t, with(TextureFilter::kLinear, TextureWrap::kRepeat), 0.0f), 1.5f);
  EXPECT_EQ(at(t, with(TextureFilter::kLinear, TextureWrap::kMirroredRepeat), 0.0f), 0);
}

TEST(Sampler, BilinearAndTrilinearWeights) {
  // 2×2: texel values 0, 1 (bottom row), 2, 3 (top row); the centre is their mean.
  const float q[] = {0, 0, 0, 1, 1, 0, 0, 1, 2, 0, 0, 1, 3, 0, 0, 1};
  Texture t(TextureTarget::k2d, TextureFormat::kRgba32f);
  t.set_image(0, 2, 2, 1, std::span<const float>(q));
  const Sampler s = with(TextureFilter::kLinear, TextureWrap::kClampToEdge);
  EXPECT_FLOAT_EQ(texture_lod(t, s, {0.5f, 0.5f, 0}, 0).r, 1.5f);
  EXPECT_FLOAT_EQ(texture_lod(t, s, {0.5f, 0.25f, 0}, 0).r, 0.5f);  // the bottom row's centres
  // u = 0.75, v = 1.25: a quarter of the way right, three quarters up: 0.25 + 0.75·2.
  EXPECT_FLOAT_EQ(texture_lod(t, s, {0.375f, 0.625f, 0}, 0).r, 1.75f);
  // A 2×2×2 volume of the values 0…7: its centre is 3.5, and each corner texel's centre itself.
  std::vector<float> v;
  for (int i = 0; i < 8; ++i) v.insert(v.end(), {static_cast<float>(i), 0, 0, 1});
  Texture volume(TextureTarget::k3d, TextureFormat::kRgba32f);
  volume.set_image(0, 2, 2, 2, std::span<const float>(v));
  EXPECT_FLOAT_EQ(texture_lod(volume, s, {0.5f, 0.5f, 0.5f}, 0).r, 3.5f);
  EXPECT_FLOAT_EQ(texture_lod(volume, s, {0.75f, 0.25f, 0.75f}, 0).r, 5);  // x 1, y 0, z 1
}

// A 2D texture of 64×64 whose level k is the constant k.
Texture levels_of_their_index() {
  Texture t(TextureTarget::k2d, TextureFormat::kRgba32f);
  for (int k = 0, n = 64; n >= 1; ++k, n /= 2) {
    std::vector<float> data;
    for (int i = 0; i < n * n; ++i) data.insert(data.end(), {static_cast<float>(k), 0, 0, 1});
    t.set_image(k, n, n, 1, std::span<const float>(data));
  }
  return t;
}

TEST(Sampler, LevelOfDetailFromTheDerivatives) {
  const Texture t = levels_of_their_index();
  Sampler s;
  const float texel = 1.0f / 64;
  EXPECT_FLOAT_EQ(query_lod(t, s, {texel, 0, 0}, {0, texel, 0}), 0);
  EXPECT_FLOAT_EQ(query_lod(t, s, {2 * texel, 0, 0}, {0, texel, 0}), 1);  // the larger one
  EXPECT_FLOAT_EQ(query_lod(t, s, {3 * texel, 4 * texel, 0}, {0, 0, 0}), std::log2(5.0f));
  EXPECT_FLOAT_EQ(query_lod(t, s, {0, 0, 9}, {0, 0, 0}), s.min_lod);  // r is not a 2D dimension
  EXPECT_FLOAT_EQ(query_lod(t, s, {4 * texel, 0, 0}, {0, 0, 0}, 0.5f), 2.5f);
  s.lod_bias = 1;
  EXPECT_FLOAT_EQ(query_lod(t, s, {4 * texel, 0, 0}, {0, 0, 0}, 0.5f), 3.5f);
  s.lod_bias = 100;  // the summed bias is limited to ±16
  EXPECT_FLOAT_EQ(query_lod(t, s, {texel, 0, 0}, {0, 0, 0}), 16);
  s.lod_bias = 0;
  s.min_lod = 1.5f;
  s.max_lod = 3;
  EXPECT_FLOAT_EQ(query_lod(t, s, {texel, 0, 0}, {0, 0, 0}), 1.5f);
  EXPECT_FLOAT_EQ(query_lod(t, s, {64 * texel, 0, 0}, {0, 0, 0}), 3);
  s.base_level = 1;  // ρ is measured in the base level's texels
  s.min_lod = -1000;
  EXPECT_FLOAT_EQ(query_lod(t, s, {2 * texel, 0, 0}, {0, 0, 0}), 0);
}

TEST(Sampler, PiecewiseLinearLogarithmIsExactAtPowersOfTwoAndSlightlyLowBetween) {
  const Texture t = levels_of_their_index();
  Sampler exact, chord;
  chord.lod_log2 = LodLog2::kPiecewiseLinear;
  float worst = 0;
  for (float rho = 0.25f; rho < 64; rho *= 1.01f) {
    const glm::vec3 d{rho / 64, 0, 0};
    const float a = query_lod(t, exact, d, {}), b = query_lod(t, chord, d, {});
    EXPECT_LE(b, a + 1e-6f) << rho;
    worst = std::max(worst, a - b);
  }
  EXPECT_LT(worst, 0.0431f);
  EXPECT_GT(worst, 0.042f);
  for (float rho : {0.5f, 1.0f, 2.0f, 16.0f})
    EXPECT_FLOAT_EQ(query_lod(t, chord, {rho / 64, 0, 0}, {}), std::log2(rho));
}

TEST(Sampler, MipmapFiltersPickAndBlendLevels) {
  const Texture t = levels_of_their_index();
  auto sample = [&](TextureFilter min, float lambda, TextureFilter mag = TextureFilter::kLinear) {
    Sampler s;
    s.min_filter = min;
    s.mag_filter = mag;
    return texture_lod(t, s, {0.3f, 0.7f, 0}, lambda).r;
  };
  using F = TextureFilter;
  // NEAREST_MIPMAP_*: d = ceil(λ + ½) − 1 past λ = ½.
  EXPECT_EQ(sample(F::kNearestMipmapNearest, 0.6f, F::kNearest), 1);
  EXPECT_EQ(sample(F::kNearestMipmapNearest, 1.4f), 1);
  EXPECT_EQ(sample(F::kNearestMipmapNearest, 1.6f), 2);
  EXPECT_EQ(sample(F::kLinearMipmapNearest, 0.4f), 0);
  EXPECT_EQ(sample(F::kLinearMipmapNearest, 0.6f), 1);
  EXPECT_FLOAT_EQ(sample(F::kLinearMipmapLinear, 1.25f), 1.25f);
  EXPECT_FLOAT_EQ(sample(F::kNearestMipmapLinear, 2.75f), 2.75f);
  EXPECT_EQ(sample(F::kLinearMipmapLinear, 9), 6);  // past the last level (1×1, level 6)
  EXPECT_EQ(sample(F::kLinear, 3), 0);              // no mipmapping: the base level
  // The switch-over point c: ½ for a LINEAR magnification with NEAREST_MIPMAP_*, else 0.
  EXPECT_EQ(sample(F::kNearestMipmapLinear, 0.4f), 0);
  EXPECT_FLOAT_EQ(sample(F::kNearestMipmapLinear, 0.6f), 0.6f);
  EXPECT_FLOAT_EQ(sample(F::kLinearMipmapLinear, 0.4f), 0.4f);
  EXPECT_FLOAT_EQ(sample(F::kNearestMipmapLinear, 0.4f, F::kNearest), 0.4f);
  // Base and max levels bound the chain.
  Sampler s;
  s.min_filter = F::kLinearMipmapLinear;
  s.base_level = 2;
  s.max_level = 3;
  EXPECT_EQ(texture_lod(t, s, {0.5f, 0.5f, 0}, -1).r, 2);
  EXPECT_FLOAT_EQ(texture_lod(t, s, {0.5f, 0.5f, 0}, 0.5f).r, 2.5f);
  EXPECT_EQ(texture_lod(t, s, {0.5f, 0.5f, 0}, 5).r, 3);
}

TEST(Sampler, AnIncompleteChainSamplesTheLevelsItHas) {
  std::vector<float> data(8 * 8 * 4, 0.25f);
  Texture t(TextureTarget::k2d, TextureFormat::kRgba32f);
  t.set_image(0, 8, 8, 1, std::span<const float>(data));
  Sampler s;  // NEAREST_MIPMAP_LINEAR
  EXPECT_EQ(texture_lod(t, s, {0.5f, 0.5f, 0}, 2).r, 0.25f);
  Texture empty(TextureTarget::k2d, TextureFormat::kRgba8);
  EXPECT_EQ(texture_lod(empty, s, {0.5f, 0.5f, 0}, 0), glm::vec4(0, 0, 0, 1));
}

TEST(Sampler, BorderColourTakesTheFormatsChannels) {
  const std::uint8_t l[] = {0};
  Texture t(TextureTarget::k2d, TextureFormat::kL8);
  t.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(l));
  Sampler s = with(TextureFilter::kNearest, TextureWrap::kClampToBorder);
  s.border_color = {0.5f, 0.25f, 0.125f, 0.75f};
  EXPECT_EQ(texture_lod(t, s, {2, 0.5f, 0}, 0), glm::vec4(0.5f, 0.5f, 0.5f, 1));
}

TEST(Sampler, ValidateRefusesWhatGlRefuses) {
  Sampler s;
  s.validate();
  s.mag_filter = TextureFilter::kLinearMipmapLinear;
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.base_level = 3;
  s.max_level = 2;
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.min_lod = 2;
  s.max_lod = 1;
  EXPECT_THROW(s.validate(), Error);
}

TEST(Sampler, HugeCoordinatesStayDefined) {
  const Texture t = ramp(4);
  const Sampler s = with(TextureFilter::kLinear, TextureWrap::kRepeat);
  for (float c : {1e20f, -1e20f, 3e9f}) {
    const float v = at(t, s, c);
    EXPECT_GE(v, 0);
    EXPECT_LE(v, 3);
  }
}

}  // namespace
}  // namespace facet::pipeline
