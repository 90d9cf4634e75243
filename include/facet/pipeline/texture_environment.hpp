// The fixed-function texture environment (GL 1.x glTexEnv): how a texture unit combines the
// fragment's colour Cf with its texel Ct. Units apply in order, each taking the previous one's
// result (multitexturing). The result depends on the texture's base format (GL 1.5 tables 3.22
// and 3.23): a luminance texel Lt has no colour of its own beyond Lt, an RGB one no alpha, an
// alpha one no colour, so those pass the fragment's through; an intensity It is all four.
//
//   function  colour (texels with one)     alpha (texels with one)    intensity's alpha
//   REPLACE   Ct                           At                         It
//   MODULATE  Cf·Ct                        Af·At                      Af·It
//   DECAL     Cf(1 − At) + Ct·At (RGBA),   Af                         (undefined)
//             Ct (RGB)
//   BLEND     Cf(1 − Ct) + Cc·Ct           Af·At                      Af(1 − It) + Ac·It
//   ADD       Cf + Ct (clamped)            Af·At                      Af + It (clamped)
//
// Cc is the unit's environment colour. DECAL is undefined for A, L, LA and I; Facet passes Cf
// through.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/sampler_lanes.hpp"
#include "facet/pipeline/shader.hpp"
#include "facet/pipeline/texture.hpp"

namespace facet::pipeline {

enum class TextureFunction : std::uint8_t { kModulate, kDecal, kBlend, kReplace, kAdd };

// "modulate", "decal", "blend", "replace" or "add"; nullopt for anything else.
std::optional<TextureFunction> parse_texture_function(std::string_view name);

glm::vec4 apply_texture_function(TextureFunction function, TextureFormat format, glm::vec4 cf,
                                 glm::vec4 ct, glm::vec4 env_color = {0, 0, 0, 0}) noexcept;

// GL_COMBINE (GL 1.5 §3.8.13, table 3.24): a unit's colour and alpha each a function of up to
// three arguments, each argument a source (this unit's texel, another unit's, the constant
// environment colour, the primary colour or the previous unit's result) through an operand
// (its colour, its alpha, or one minus either), the result scaled by 1, 2 or 4 and clamped.
enum class CombineFunction : std::uint8_t {
  kReplace,      // a0
  kModulate,     // a0·a1
  kAdd,          // a0 + a1
  kAddSigned,    // a0 + a1 − ½
  kInterpolate,  // a0·a2 + a1·(1 − a2)
  kSubtract,     // a0 − a1
  kDot3Rgb,  // 4·((r0 − ½)(r1 − ½) + (g0 − ½)(g1 − ½) + (b0 − ½)(b1 − ½)) in r, g and b
  kDot3Rgba  // the same in all four (the alpha function unused)
};
enum class CombineSourceKind : std::uint8_t {
  kTexture,
  kTextureUnit,
  kConstant,
  kPrimary,
  kPrevious
};
enum class CombineOperand : std::uint8_t { kColor, kOneMinusColor, kAlpha, kOneMinusAlpha };

struct CombineArgument {
  CombineSourceKind source = CombineSourceKind::kTexture;
  int unit = 0;  // for kTextureUnit
  CombineOperand operand = CombineOperand::kColor;
};

struct TextureCombine {
  CombineFunction rgb = CombineFunction::kModulate, alpha = CombineFunction::kModulate;
  std::array<CombineArgument, 3> rgb_args{}, alpha_args{};
  float rgb_scale = 1, alpha_scale = 1;
};

// What the arguments read: `texels` holds every unit's texel (the crossbar's sources), `unit` is
// this unit's index in it.
struct CombineInputs {
  std::span<const glm::vec4> texels;
  int unit = 0;
  glm::vec4 constant{0}, primary{0}, previous{0};
};

glm::vec4 combine(const TextureCombine& c, const CombineInputs& in) noexcept;

// One fixed-function texture unit: a texture, how it is sampled and how it combines.
struct TextureUnit {
  const Texture* texture = nullptr;
  Sampler sampler;
  TextureFunction function = TextureFunction::kModulate;
  glm::vec4 env_color{0, 0, 0, 0};
  // A depth texture (its depth in red, or the sampler's comparison's result) read as
  // GL_DEPTH_TEXTURE_MODE says: as a luminance (kL8), an intensity (kI8) or an alpha (kA8),
  // which is the format the texture function then takes it for.
  std::optional<TextureFormat> depth_as;
};

// The format the unit's texture function takes its texels for.
inline TextureFormat unit_format(const TextureUnit& unit) noexcept {
  return unit.depth_as.value_or(unit.texture->format());
}

// The unit's texel for interpolated coordinates (s, t, r, q) changing by ddx and ddy per pixel:
// the projective division (s/q, t/q, r/q), whose derivatives are taken across the fragment's
// 2×2 quad as a GPU takes them, then a lookup in the texture (cube maps by direction), a depth
// texture's value spread as depth_as says.
glm::vec4 unit_texel(const TextureUnit& unit, glm::vec4 strq, glm::vec4 ddx,
                     glm::vec4 ddy) noexcept;

// The fragment colour after the unit: its function applied to cf and its texel.
inline glm::vec4 apply_texture_unit(const TextureUnit& unit, glm::vec4 cf, glm::vec4 strq,
                                    glm::vec4 ddx, glm::vec4 ddy) noexcept {
  return apply_texture_function(unit.function, unit_format(unit), cf,
                                unit_texel(unit, strq, ddx, ddy), unit.env_color);
}

// The same in lanes (lane shaders, shader.hpp): each lane takes apply_texture_function's
// operations on its own fragment.
template <typename V>
FACET_LANE_INLINE ColorLanes<V> apply_texture_function(TextureFunction function,
                                                       TextureFormat format,
                                                       const ColorLanes<V>& cf,
                                                       const ColorLanes<V>& ct,
                                                       glm::vec4 cc = {0, 0, 0, 0}) noexcept {
  const bool color = has_color(format), alpha = has_alpha(format);
  const bool intensity = format == TextureFormat::kI8;
  const V one = V{} + 1.0f;
  const auto min1 = [&](const V& x) { return simd::select(one < x, one, x); };  // glm::min(x, 1)
  const V product_alpha = alpha ? cf.a * ct.a : cf.a;
  switch (function) {
    case TextureFunction::kReplace:
      return color ? ColorLanes<V>{ct.r, ct.g, ct.b, alpha ? ct.a : cf.a}
                   : ColorLanes<V>{cf.r, cf.g, cf.b, ct.a};
    case TextureFunction::kModulate:
      if (!color) return {cf.r, cf.g, cf.b, product_alpha};
      return {cf.r * ct.r, cf.g * ct.g, cf.b * ct.b, product_alpha};
    case TextureFunction::kDecal: {
      if (format == TextureFormat::kRgb8) return {ct.r, ct.g, ct.b, cf.a};
      if (format != TextureFormat::kRgba8 && format != TextureFormat::kRgba32f) return cf;
      const V keep = 1.0f - ct.a;  // glm::mix(f, t, a) = f·(1 − a) + t·a
      return {cf.r * keep + ct.r * ct.a, cf.g * keep + ct.g * ct.a, cf.b * keep + ct.b * ct.a,
              cf.a};
    }
    case TextureFunction::kBlend: {
      const V a = intensity ? cf.a * (1.0f - ct.a) + cc.a * ct.a : product_alpha;
      if (!color) return {cf.r, cf.g, cf.b, a};
      return {cf.r * (1.0f - ct.r) + cc.r * ct.r, cf.g * (1.0f - ct.g) + cc.g * ct.g,
              cf.b * (1.0f - ct.b) + cc.b * ct.b, a};
    }
    case TextureFunction::kAdd: {
      const V a = intensity ? min1(cf.a + ct.a) : product_alpha;
      if (!color) return {cf.r, cf.g, cf.b, a};
      return {min1(cf.r + ct.r), min1(cf.g + ct.g), min1(cf.b + ct.b), a};
    }
  }
  return cf;
}

// A texture unit for lane shaders: unit_texel and apply_texture_unit over lanes of fragments,
// each lane's result the one the unit gives that fragment alone. 2D textures sample in lanes
// (LaneSampler); the others fragment by fragment through unit_texel.
class LaneTextureUnit {
 public:
  // The unit's texture must outlive this.
  explicit LaneTextureUnit(const TextureUnit& unit) : unit_(unit) {
    if (LaneSampler::accepts(*unit.texture, unit.sampler))
      lanes_.emplace(*unit.texture, unit.sampler);
  }

  const TextureUnit& unit() const noexcept { return unit_; }

  // unit_texel for the lanes whose bit is set in `live` (the others are 0).
  template <typename V>
  FACET_LANE_INLINE ColorLanes<V> texel(const std::array<V, 4>& strq, const std::array<V, 4>& ddx,
                                        const std::array<V, 4>& ddy, unsigned live) const noexcept {
    constexpr int kW = simd::kWidth<V>;
    if (!lanes_) {
      std::array<simd::F4, kW> texels{};
      for (; live != 0; live &= live - 1) {
        const int i = __builtin_ctz(live);
        const auto at = [i](const std::array<V, 4>& v) {
          return glm::vec4(v[0][i], v[1][i], v[2][i], v[3][i]);
        };
        texels[static_cast<std::size_t>(i)] =
            detail::lanes_of(unit_texel(unit_, at(strq), at(ddx), at(ddy)));
      }
      return detail::transpose_texels<V>(texels);
    }
    // unit_texel's projective division: the coordinates at the fragment and at its quad
    // neighbours, divided where some q is not 1, their differences the derivatives.
    std::array<V, 3> p{}, dx{}, dy{};
    for (std::size_t k = 0; k < 3; ++k) {
      p[k] = strq[k];
      dx[k] = (strq[k] + ddx[k]) - p[k];
      dy[k] = (strq[k] + ddy[k]) - p[k];
    }
    const V qx = strq[3] + ddx[3], qy = strq[3] + ddy[3];
    const auto divide = (strq[3] != 1.0f) | (qx != 1.0f) | (qy != 1.0f);
    if (simd::lane_bits(divide) & live) {
      for (std::size_t k = 0; k < 3; ++k) {
        const V pk = p[k] / strq[3];
        dx[k] = simd::select(divide, (strq[k] + ddx[k]) / qx - pk, dx[k]);
        dy[k] = simd::select(divide, (strq[k] + ddy[k]) / qy - pk, dy[k]);
        p[k] = simd::select(divide, pk, p[k]);
      }
    }
    return lanes_->grad(p[0], p[1], dx, dy, live);
  }

  // apply_texture_unit in lanes.
  template <typename V>
  FACET_LANE_INLINE ColorLanes<V> apply(const ColorLanes<V>& cf, const std::array<V, 4>& strq,
                                        const std::array<V, 4>& ddx, const std::array<V, 4>& ddy,
                                        unsigned live) const noexcept {
    return apply_texture_function(unit_.function, unit_.texture->format(), cf,
                                  texel(strq, ddx, ddy, live), unit_.env_color);
  }

 private:
  TextureUnit unit_;
  std::optional<LaneSampler> lanes_;
};

}  // namespace facet::pipeline
