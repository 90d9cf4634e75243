// The fixed-function texture functions, entry by entry against GL 1.5's tables 3.22 and 3.23;
// texture units over lanes of fragments against the unit fragment by fragment.
#include "facet/pipeline/texture_environment.hpp"

#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace facet::pipeline {
namespace {

constexpr glm::vec4 kCf{0.5f, 0.25f, 1.0f, 0.5f};
constexpr glm::vec4 kCc{1.0f, 0.0f, 0.5f, 1.0f};

glm::vec4 apply(TextureFunction f, TextureFormat format, glm::vec4 ct) {
  return apply_texture_function(f, format, kCf, ct, kCc);
}

TEST(TextureEnvironment, RgbaTexels) {
  const glm::vec4 ct{0.5f, 1.0f, 0.0f, 0.25f};
  using F = TextureFunction;
  const auto rgba = TextureFormat::kRgba8;
  EXPECT_EQ(apply(F::kReplace, rgba, ct), ct);
  EXPECT_EQ(apply(F::kModulate, rgba, ct), glm::vec4(0.25f, 0.25f, 0, 0.125f));
  // DECAL: Cf(1 − At) + Ct·At, Af.
  EXPECT_EQ(apply(F::kDecal, rgba, ct), glm::vec4(0.5f, 0.4375f, 0.75f, 0.5f));
  // BLEND: Cf(1 − Ct) + Cc·Ct, Af·At.
  EXPECT_EQ(apply(F::kBlend, rgba, ct), glm::vec4(0.75f, 0, 1, 0.125f));
  EXPECT_EQ(apply(F::kAdd, rgba, ct), glm::vec4(1, 1, 1, 0.125f));
}

TEST(TextureEnvironment, RgbTexelsKeepTheFragmentsAlpha) {
  const glm::vec4 ct{0.5f, 1.0f, 0.0f, 1.0f};
  using F = TextureFunction;
  const auto rgb = TextureFormat::kRgb8;
  EXPECT_EQ(apply(F::kReplace, rgb, ct), glm::vec4(0.5f, 1, 0, 0.5f));
  EXPECT_EQ(apply(F::kModulate, rgb, ct), glm::vec4(0.25f, 0.25f, 0, 0.5f));
  EXPECT_EQ(apply(F::kDecal, rgb, ct), glm::vec4(0.5f, 1, 0, 0.5f));
  EXPECT_EQ(apply(F::kAdd, rgb, ct), glm::vec4(1, 1, 1, 0.5f));
}

TEST(TextureEnvironment, LuminanceTexels) {
  const glm::vec4 lt{0.5f, 0.5f, 0.5f, 1.0f}, lat{0.5f, 0.5f, 0.5f, 0.5f};
  using F = TextureFunction;
  EXPECT_EQ(apply(F::kReplace, TextureFormat::kL8, lt), glm::vec4(0.5f, 0.5f, 0.5f, 0.5f));
  EXPECT_EQ(apply(F::kReplace, TextureFormat::kLa8, lat), lat);
  EXPECT_EQ(apply(F::kModulate, TextureFormat::kL8, lt), glm::vec4(0.25f, 0.125f, 0.5f, 0.5f));
  EXPECT_EQ(apply(F::kModulate, TextureFormat::kLa8, lat), glm::vec4(0.25f, 0.125f, 0.5f, 0.25f));
  EXPECT_EQ(apply(F::kDecal, TextureFormat::kLa8, lat), kCf);  // undefined in GL: Cf
  EXPECT_EQ(apply(F::kBlend, TextureFormat::kL8, lt), glm::vec4(0.75f, 0.125f, 0.75f, 0.5f));
}

TEST(TextureEnvironment, AlphaTexelsKeepTheFragmentsColour) {
  const glm::vec4 at{0, 0, 0, 0.5f};
  using F = TextureFunction;
  const auto a = TextureFormat::kA8;
  EXPECT_EQ(apply(F::kReplace, a, at), glm::vec4(0.5f, 0.25f, 1.0f, 0.5f));
  EXPECT_EQ(apply(F::kModulate, a, at), glm::vec4(0.5f, 0.25f, 1.0f, 0.25f));
  EXPECT_EQ(apply(F::kDecal, a, at), kCf);  // undefined in GL: Cf
  EXPECT_EQ(apply(F::kBlend, a, at), glm::vec4(0.5f, 0.25f, 1.0f, 0.25f));
  EXPECT_EQ(apply(F::kAdd, a, at), glm::vec4(0.5f, 0.25f, 1.0f, 0.25f));
}

TEST(TextureEnvironment, IntensityTexelsAreAllFourComponents) {
  const glm::vec4 it{0.5f, 0.5f, 0.5f, 0.5f};
  using F = TextureFunction;
  const auto i = TextureFormat::kI8;
  EXPECT_EQ(apply(F::kReplace, i, it), it);
  EXPECT_EQ(apply(F::kModulate, i, it), glm::vec4(0.25f, 0.125f, 0.5f, 0.25f));
  EXPECT_EQ(apply(F::kDecal, i, it), kCf);  // undefined in GL: Cf
  // Cf(1 − It) + Cc·It in all four, Ac = 1.
  EXPECT_EQ(apply(F::kBlend, i, it), glm::vec4(0.75f, 0.125f, 0.75f, 0.75f));
  EXPECT_EQ(apply(F::kAdd, i, it), glm::vec4(1.0f, 0.75f, 1.0f, 1.0f));
}

// GL_COMBINE, function by function (GL 1.5 table 3.24), with sources and operands.
TEST(TextureCombine, FunctionsSourcesOperandsAndScales) {
  const glm::vec4 texels[] = {{0.5f, 0.25f, 1.0f, 0.5f}, {1.0f, 0.5f, 0.0f, 0.25f}};
  CombineInputs in;
  in.texels = texels;
  in.unit = 0;
  in.constant = {0.2f, 0.4f, 0.6f, 0.8f};
  in.primary = {1, 1, 1, 1};
  in.previous = {0.5f, 0.5f, 0.5f, 1.0f};
  using F = CombineFunction;
  using S = CombineSourceKind;
  using O = CombineOperand;
  TextureCombine c;  // MODULATE of texture and previous
  c.rgb_args = {{{S::kTexture}, {S::kPrevious}, {S::kConstant}}};
  c.alpha_args = {{{S::kTexture, 0, O::kAlpha}, {S::kPrevious, 0, O::kAlpha}, {}}};
  EXPECT_EQ(combine(c, in), glm::vec4(0.25f, 0.125f, 0.5f, 0.5f));
  c.rgb = F::kAdd;
  c.rgb_scale = 2;
  EXPECT_EQ(combine(c, in), glm::vec4(1.0f, 1.0f, 1.0f, 0.5f));  // 2·(t + p), clamped
  c.rgb = F::kAddSigned;
  c.rgb_scale = 1;
  EXPECT_EQ(combine(c, in), glm::vec4(0.5f, 0.25f, 1.0f, 0.5f));
  c.rgb = F::kSubtract;
  EXPECT_EQ(combine(c, in), glm::vec4(0.0f, 0.0f, 0.5f, 0.5f));  // clamped at 0
  c.rgb = F::kInterpolate;                                       // t·Cc + p·(1 − Cc)
  EXPECT_FLOAT_EQ(combine(c, in).r, 0.5f * 0.2f + 0.5f * 0.8f);
  // The crossbar and the operands: 1 − unit 1's colour, unit 1's alpha.
  c.rgb = F::kReplace;
  c.rgb_args[0] = {S::kTextureUnit, 1, O::kOneMinusColor};
  c.alpha = F::kReplace;
  c.alpha_args[0] = {S::kTextureUnit, 1, O::kOneMinusAlpha};
  EXPECT_EQ(combine(c, in), glm::vec4(0.0f, 0.5f, 1.0f, 0.75f));
  c.rgb_args[0] = {S::kConstant, 0, O::kAlpha};
  EXPECT_EQ(combine(c, in), glm::vec4(0.8f, 0.8f, 0.8f, 0.75f));
  // DOT3 of texture and primary: 4·(0·½ + (−¼)·½ + ½·½) = ½.
  c.rgb = F::kDot3Rgb;
  c.rgb_args = {{{S::kTexture}, {S::kPrimary}, {}}};
  EXPECT_EQ(combine(c, in), glm::vec4(0.5f, 0.5f, 0.5f, 0.75f));
  c.rgb = F::kDot3Rgba;
  EXPECT_EQ(combine(c, in), glm::vec4(0.5f));
}

bool same_bits(float a, float b) {
  std::uint32_t x, y;
  std::memcpy(&x, &a, 4);
  std::memcpy(&y, &b, 4);
  return x == y;
}

// LaneTextureUnit::apply on four lanes, and on eight compiled for AVX2 (where eight-lane code
// runs: lanes.hpp), into `out`.
void apply_lanes(const LaneTextureUnit& lanes, const ColorLanes<simd::F4>& cf,
                 const std::array<simd::F4, 4>& strq, const std::array<simd::F4, 4>& ddx,
                 const std::array<simd::F4, 4>& ddy, unsigned live, ColorLanes<simd::F4>& out) {
  out = lanes.apply(cf, strq, ddx, ddy, live);
}
FACET_TARGET_AVX2 void apply_lanes(const LaneTextureUnit& lanes, const ColorLanes<simd::F8>& cf,
                                   const std::array<simd::F8, 4>& strq,
                                   const std::array<simd::F8, 4>& ddx,
                                   const std::array<simd::F8, 4>& ddy, unsigned live,
                                   ColorLanes<simd::F8>& out) {
  out = lanes.apply(cf, strq, ddx, ddy, live);
}

// Every lane of LaneTextureUnit::apply is apply_texture_unit for that lane's fragment, bit for
// bit: random coordinates (projective ones with q ≠ 1 too), derivatives from a thousandth of a
// texel to hundreds, every filter, wrap and function, and lanes left out of `live`.
template <typename V>
void expect_lanes_match_the_unit() {
  constexpr int kW = simd::kWidth<V>;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coord(-2.5f, 2.5f), unit_interval(0, 1), scale(-12, 3);
  // A texture of each 8-bit format, the functions' cases by base format.
  const TextureFormat formats[] = {TextureFormat::kRgba8, TextureFormat::kRgb8, TextureFormat::kL8,
                                   TextureFormat::kLa8,   TextureFormat::kA8,   TextureFormat::kI8};
  std::vector<Texture> textures;
  for (TextureFormat format : formats) {
    Texture& texture = textures.emplace_back(TextureTarget::k2d, format);
    std::vector<std::uint8_t> data(32 * 16 * static_cast<std::size_t>(channels_of(format)));
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 73 % 256);
    texture.set_image(0, 32, 16, 1, data);
    texture.generate_mipmaps();
  }
  const TextureFilter filters[] = {TextureFilter::kNearest,
                                   TextureFilter::kLinear,
                                   TextureFilter::kNearestMipmapNearest,
                                   TextureFilter::kLinearMipmapNearest,
                                   TextureFilter::kNearestMipmapLinear,
                                   TextureFilter::kLinearMipmapLinear};
  const TextureWrap wraps[] = {TextureWrap::kRepeat, TextureWrap::kMirroredRepeat,
                               TextureWrap::kClampToEdge, TextureWrap::kClampToBorder};
  int checked = 0;
  for (int round = 0; round < 400; ++round) {
    TextureUnit unit;
    unit.texture = &textures[static_cast<std::size_t>(round / 3 % 6)];
    unit.sampler.min_filter = filters[round % 6];
    unit.sampler.mag_filter = round % 4 < 2 ? TextureFilter::kLinear : TextureFilter::kNearest;
    unit.sampler.wrap_s = wraps[round % 4];
    unit.sampler.wrap_t = wraps[round / 4 % 4];
    unit.sampler.border_color = {0.1f, 0.2f, 0.3f, 0.4f};
    unit.sampler.lod_log2 = round % 3 == 0 ? LodLog2::kExact : LodLog2::kPiecewiseLinear;
    unit.sampler.lod_bias = round % 5 == 0 ? 0.7f : 0.0f;
    unit.function = static_cast<TextureFunction>(round % 5);
    unit.env_color = {0.9f, 0.5f, 0.1f, 1};
    const LaneTextureUnit lanes(unit);
    std::array<V, 4> strq{}, ddx{}, ddy{};
    ColorLanes<V> cf{};
    const bool projective = round % 2 == 1;
    for (int i = 0; i < kW; ++i) {
      const float step = std::exp2(scale(rng)) / 8;
      for (std::size_t k = 0; k < 3; ++k) {
        strq[k][i] = coord(rng);
        ddx[k][i] = step * coord(rng);
        ddy[k][i] = step * coord(rng);
      }
      strq[3][i] = projective ? 0.5f + 2 * unit_interval(rng) : 1.0f;
      ddx[3][i] = projective ? 0.01f * coord(rng) : 0.0f;
      ddy[3][i] = projective ? 0.01f * coord(rng) : 0.0f;
      cf.r[i] = unit_interval(rng);
      cf.g[i] = unit_interval(rng);
      cf.b[i] = unit_interval(rng);
      cf.a[i] = unit_interval(rng);
    }
    const unsigned live = round % 7 == 0 ? 0x5u : (1u << kW) - 1;
    ColorLanes<V> out;
    apply_lanes(lanes, cf, strq, ddx, ddy, live, out);
    for (int i = 0; i < kW; ++i) {
      if (!((live >> i) & 1)) continue;
      const auto at = [i](const std::array<V, 4>& v) {
        return glm::vec4(v[0][i], v[1][i], v[2][i], v[3][i]);
      };
      const glm::vec4 expected = apply_texture_unit(unit, {cf.r[i], cf.g[i], cf.b[i], cf.a[i]},
                                                    at(strq), at(ddx), at(ddy));
      const bool same = same_bits(out.r[i], expected.r) && same_bits(out.g[i], expected.g) &&
                        same_bits(out.b[i], expected.b) && same_bits(out.a[i], expected.a);
      EXPECT_TRUE(same) << "round " << round << " lane " << i << ": " << out.r[i] << " " << out.g[i]
                        << " " << out.b[i] << " " << out.a[i] << " vs " << expected.r << " "
                        << expected.g << " " << expected.b << " " << expected.a;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300 * kW);
}

TEST(LaneTextureUnit, FourLanesMatchTheUnit) {
  expect_lanes_match_the_unit<simd::F4>();
}

TEST(LaneTextureUnit, EightLanesMatchTheUnit) {
  if (!simd::avx2()) GTEST_SKIP() << "eight lanes run only with AVX2";
  expect_lanes_match_the_unit<simd::F8>();
}

}  // namespace
}  // namespace facet::pipeline
