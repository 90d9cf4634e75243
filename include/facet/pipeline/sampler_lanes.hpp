// Sampling a 2D texture for lanes of fragments (simd::F4 or simd::F8 at once): a lane shader's
// counterpart of texture_grad (sampler.hpp).
//
// ρ², λ (with the piecewise-linear log2), the choice of levels, the texel coordinates, their
// floors, fractions and wraps are lane arithmetic that mirrors sampler.hpp's detail functions
// operation for operation; the texel loads and the bilinear blends go lane by lane (four floats
// at once, or eight where a lane blends two levels: both levels' blends in one operation), and
// whatever is rare (exact log2, a filter that differs between lanes, sides that are not powers
// of two under REPEAT) through those functions themselves. So every lane's texel is the one
// texture_grad returns for that fragment, bit for bit (tests/pipeline/
// texture_environment_test.cpp, lane_raster_test.cpp). The sampler is prepared once per draw:
// the levels it may read, the border colour in the texture's format, the switch-over point.
#pragma once

#include <array>

#include <glm/vec4.hpp>

#include "facet/core/lanes.hpp"
#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/shader.hpp"
#include "facet/pipeline/texture.hpp"

namespace facet::pipeline {

namespace detail {

// Texels (r, g, b, a), one per lane, as one vector per channel.
template <typename V>
FACET_LANE_INLINE ColorLanes<V> transpose_texels(const std::array<simd::F4, simd::kWidth<V>>& x) {
  using simd::F4;
  const auto four = [](const F4& a, const F4& b, const F4& c, const F4& d) {
    const F4 ab_lo = __builtin_shufflevector(a, b, 0, 4, 1, 5);
    const F4 ab_hi = __builtin_shufflevector(a, b, 2, 6, 3, 7);
    const F4 cd_lo = __builtin_shufflevector(c, d, 0, 4, 1, 5);
    const F4 cd_hi = __builtin_shufflevector(c, d, 2, 6, 3, 7);
    return std::array<F4, 4>{__builtin_shufflevector(ab_lo, cd_lo, 0, 1, 4, 5),
                             __builtin_shufflevector(ab_lo, cd_lo, 2, 3, 6, 7),
                             __builtin_shufflevector(ab_hi, cd_hi, 0, 1, 4, 5),
                             __builtin_shufflevector(ab_hi, cd_hi, 2, 3, 6, 7)};
  };
  const std::array<F4, 4> lo = four(x[0], x[1], x[2], x[3]);
  if constexpr (simd::kWidth<V> == 4) {
    return {lo[0], lo[1], lo[2], lo[3]};
  } else {
    const std::array<F4, 4> hi = four(x[4], x[5], x[6], x[7]);
    return {__builtin_shufflevector(lo[0], hi[0], 0, 1, 2, 3, 4, 5, 6, 7),
            __builtin_shufflevector(lo[1], hi[1], 0, 1, 2, 3, 4, 5, 6, 7),
            __builtin_shufflevector(lo[2], hi[2], 0, 1, 2, 3, 4, 5, 6, 7),
            __builtin_shufflevector(lo[3], hi[3], 0, 1, 2, 3, 4, 5, 6, 7)};
  }
}

}  // namespace detail

class LaneSampler {
 public:
  // Whether lanes can sample this texture: a 2D one with its base level, sampled without depth
  // comparison, nor GL_CLAMP. Others (1D, 3D, cube maps, shadow maps) go fragment by fragment.
  static bool accepts(const Texture& texture, const Sampler& sampler) noexcept {
    return texture.target() == TextureTarget::k2d && texture.level_count() > 0 &&
           !sampler.compare && sampler.wrap_s != TextureWrap::kClamp &&
           sampler.wrap_t != TextureWrap::kClamp;
  }

  // The texture must be accepted and outlive the sampler.
  LaneSampler(const Texture& texture, const Sampler& sampler)
      : texture_(&texture), sampler_(sampler) {
    const int count = texture.level_count();
    base_ = std::clamp(sampler.base_level, 0, count - 1);
    last_ = std::max(base_, std::min(sampler.max_level, count - 1));
    switch_over_ = detail::switch_over(sampler);
    border_ = detail::lanes_of(detail::border_of(texture.format(), sampler.border_color));
    const int query_base = std::max(0, sampler.base_level);  // query_lod's base
    width_ = static_cast<float>(std::max(1, texture.width() >> query_base));
    height_ = static_cast<float>(std::max(1, texture.height() >> query_base));
    const auto power_of_two = [](int n) { return (n & (n - 1)) == 0; };
    width0_ = texture.width();
    height0_ = texture.height();
    for (int l = 0; l < count && l < kLevels; ++l) {
      const TextureLevel& level = texture.level(l);
      texels_[static_cast<std::size_t>(l)] = level.texels.data();
      power_of_two_ = power_of_two_ && power_of_two(level.width) && power_of_two(level.height);
    }
    border_mode_ = sampler.wrap_s == TextureWrap::kClampToBorder ||
                   sampler.wrap_t == TextureWrap::kClampToBorder;
  }

  const Texture& texture() const noexcept { return *texture_; }
  const Sampler& sampler() const noexcept { return sampler_; }

  // texture_grad(texture, sampler, (s, t, r), ddx, ddy, bias) in each lane whose bit is set in
  // `live` (the others are 0). r takes part in the derivatives only, as query_lod has it.
  template <typename V>
  FACET_LANE_INLINE ColorLanes<V> grad(V s, V t, const std::array<V, 3>& ddx,
                                       const std::array<V, 3>& ddy, unsigned live,
                                       float bias = 0) const noexcept {
    constexpr int kW = simd::kWidth<V>;
    using I = simd::Mask<V>;
    std::array<simd::F4, kW> texels{};
    if (!lod_matters(sampler_)) {
      // The base level by the one filter, whatever λ (texture_grad skips it too).
      fetch<V>(I{} + base_, s, t, sampler_.mag_filter == TextureFilter::kLinear, live, texels);
      return detail::transpose_texels<V>(texels);
    }
    // query_lod's ρ²: the derivatives scaled by the base level's size (a 2D texture's depth
    // scale is 0), the larger squared length (glm::dot's order, std::max's choice).
    const V sx = ddx[0] * width_, tx = ddx[1] * height_, rx = ddx[2] * 0.0f;
    const V sy = ddy[0] * width_, ty = ddy[1] * height_, ry = ddy[2] * 0.0f;
    const V lx = sx * sx + tx * tx + rx * rx, ly = sy * sy + ty * ty + ry * ry;
    const V rho2 = simd::select(lx < ly, ly, lx);
    // λ and texture_lod's choice of levels.
    const V lambda = lod_lanes(rho2, bias, live);
    I first{}, second{};
    V weight{};
    I linear_lanes{};
    choose_lanes(lambda, first, second, weight, linear_lanes);
    const unsigned linear = simd::lane_bits(linear_lanes) & live;
    const unsigned blended = simd::lane_bits(weight != 0.0f) & live;
    // Lanes blending two levels, LINEAR in each (LINEAR_MIPMAP_LINEAR between levels), blend
    // all three ways at once; the rest by their filter, a level at a time.
    const unsigned trilinear = linear & blended;
    if (trilinear != 0) {
      const Taps<V> a = taps(first, s, t), b = taps(second, s, t);
      if (border_mode_)
        blend_trilinear<true>(a, b, first, second, weight, trilinear, texels);
      else
        blend_trilinear<false>(a, b, first, second, weight, trilinear, texels);
    }
    live &= ~trilinear;
    // Lanes magnified and minified by different filters (a switch-over inside the chunk) take
    // two passes, one per filter.
    for (const bool filter_linear : {false, true}) {
      const unsigned lanes = filter_linear ? linear & live : live & ~linear;
      if (lanes == 0) continue;
      fetch<V>(first, s, t, filter_linear, lanes, texels);
      unsigned both = blended & lanes;
      if (both == 0) continue;
      std::array<simd::F4, kW> next{};  // the second level's texels, only where blended
      fetch<V>(second, s, t, filter_linear, both, next);
      for (; both != 0; both &= both - 1) {
        const auto i = static_cast<std::size_t>(__builtin_ctz(both));
        texels[i] = detail::lerp(texels[i], next[i], weight[static_cast<int>(i)]);
      }
    }
    return detail::transpose_texels<V>(texels);
  }

 private:
  static constexpr int kLevels = 16;  // 1 + log2 Texture::kMaxSize, and one to spare

  // sample_2d's LINEAR taps at each lane's level: the four texels' indices, (i0, j0), (i1, j0),
  // (i0, j1) and (i1, j1), −1 where CLAMP_TO_BORDER puts one outside; the fractions along s
  // and t.
  template <typename V>
  struct Taps {
    std::array<simd::Mask<V>, 4> index;
    V fx, fy;
  };

  // A level's sides are the base image's halved per level, down to 1 (Texture keeps GL's
  // chain).
  template <typename I>
  FACET_LANE_INLINE void level_sides(const I& level, I& w, I& h) const noexcept {
    const I one = I{} + 1;
    const I w0 = (I{} + width0_) >> level, h0 = (I{} + height0_) >> level;
    w = w0 < one ? one : w0;
    h = h0 < one ? one : h0;
  }

  template <typename V>
  FACET_LANE_INLINE Taps<V> taps(const simd::Mask<V>& level, V s, V t) const noexcept {
    using I = simd::Mask<V>;
    I w{}, h{};
    level_sides(level, w, h);
    const V uu = s * simd::detail::to_float(w) - 0.5f, vv = t * simd::detail::to_float(h) - 0.5f;
    const I i = floor_index(uu), j = floor_index(vv);
    const I i0 = wrap_lanes(i, w, sampler_.wrap_s), i1 = wrap_lanes(i + 1, w, sampler_.wrap_s);
    const I j0 = wrap_lanes(j, h, sampler_.wrap_t), j1 = wrap_lanes(j + 1, h, sampler_.wrap_t);
    const I row0 = j0 * w, row1 = j1 * w;
    const I none = I{} - 1;
    // A wrapped index is negative only outside a CLAMP_TO_BORDER side.
    return {{(i0 | j0) < 0 ? none : row0 + i0, (i1 | j0) < 0 ? none : row0 + i1,
             (i0 | j1) < 0 ? none : row1 + i0, (i1 | j1) < 0 ? none : row1 + i1},
            uu - floor(uu),
            vv - floor(vv)};
  }

  // detail::sample_2d in lanes, for the lanes set in `live`, each at its own level: the texel
  // coordinates, their floors and fractions and the wrap in lanes, the texel loads and the
  // blends (with each lane's fractions, as sample_2d blends them) lane by lane.
  template <typename V>
  FACET_LANE_INLINE void fetch(const simd::Mask<V>& level, V s, V t, bool linear, unsigned live,
                               std::array<simd::F4, simd::kWidth<V>>& out) const noexcept {
    using I = simd::Mask<V>;
    if (!linear) {
      I w{}, h{};
      level_sides(level, w, h);
      const V u = s * simd::detail::to_float(w), v = t * simd::detail::to_float(h);
      const I i = wrap_lanes(floor_index(u), w, sampler_.wrap_s);
      const I j = wrap_lanes(floor_index(v), h, sampler_.wrap_t);
      const I index = (i | j) < 0 ? I{} - 1 : j * w + i;
      for (; live != 0; live &= live - 1) {
        const int k = __builtin_ctz(live);
        out[static_cast<std::size_t>(k)] = texel<true>(texels_[level_at(level, k)], index[k]);
      }
      return;
    }
    const Taps<V> a = taps(level, s, t);
    if (border_mode_)
      blend_bilinear<true>(a, level, live, out);
    else
      blend_bilinear<false>(a, level, live, out);
  }

  // sample_2d's LINEAR blend of taps a on each lane's level, for the lanes set in `live`.
  template <bool kBorder, typename V>
  FACET_LANE_INLINE void blend_bilinear(const Taps<V>& a, const simd::Mask<V>& level, unsigned live,
                                        std::array<simd::F4, simd::kWidth<V>>& out) const noexcept {
    for (; live != 0; live &= live - 1) {
      const int k = __builtin_ctz(live);
      const glm::vec4* p = texels_[level_at(level, k)];
      const auto& x = a.index;
      const simd::F4 bottom =
          detail::lerp(texel<kBorder>(p, x[0][k]), texel<kBorder>(p, x[1][k]), a.fx[k]);
      const simd::F4 top =
          detail::lerp(texel<kBorder>(p, x[2][k]), texel<kBorder>(p, x[3][k]), a.fx[k]);
      out[static_cast<std::size_t>(k)] = detail::lerp(bottom, top, a.fy[k]);
    }
  }

  // fetch's LINEAR blends on the levels `first` (taps a) and `second` (taps b), and grad's blend
  // between them by `weight`, for the lanes set in `live`: the two levels' texels side by side
  // in eight floats, so that one operation blends both (each element as sample_2d has it).
  template <bool kBorder, typename V>
  FACET_LANE_INLINE void blend_trilinear(
      const Taps<V>& a, const Taps<V>& b, const simd::Mask<V>& first, const simd::Mask<V>& second,
      const V& weight, unsigned live, std::array<simd::F4, simd::kWidth<V>>& out) const noexcept {
    using simd::F4;
    using simd::F8;
    for (; live != 0; live &= live - 1) {
      const int k = __builtin_ctz(live);
      const glm::vec4* p = texels_[level_at(first, k)];
      const glm::vec4* q = texels_[level_at(second, k)];
      const F4 p0 = texel<kBorder>(p, a.index[0][k]), q0 = texel<kBorder>(q, b.index[0][k]);
      const F4 p1 = texel<kBorder>(p, a.index[1][k]), q1 = texel<kBorder>(q, b.index[1][k]);
      const F4 p2 = texel<kBorder>(p, a.index[2][k]), q2 = texel<kBorder>(q, b.index[2][k]);
      const F4 p3 = texel<kBorder>(p, a.index[3][k]), q3 = texel<kBorder>(q, b.index[3][k]);
      const float ax = a.fx[k], bx = b.fx[k], ay = a.fy[k], by = b.fy[k];
      const F8 fx{ax, ax, ax, ax, bx, bx, bx, bx}, fy{ay, ay, ay, ay, by, by, by, by};
      const F8 bottom = (1.0f - fx) * __builtin_shufflevector(p0, q0, 0, 1, 2, 3, 4, 5, 6, 7) +
                        fx * __builtin_shufflevector(p1, q1, 0, 1, 2, 3, 4, 5, 6, 7);
      const F8 top = (1.0f - fx) * __builtin_shufflevector(p2, q2, 0, 1, 2, 3, 4, 5, 6, 7) +
                     fx * __builtin_shufflevector(p3, q3, 0, 1, 2, 3, 4, 5, 6, 7);
      const F8 levels = (1.0f - fy) * bottom + fy * top;
      out[static_cast<std::size_t>(k)] =
          detail::lerp(__builtin_shufflevector(levels, levels, 0, 1, 2, 3),
                       __builtin_shufflevector(levels, levels, 4, 5, 6, 7), weight[k]);
    }
  }

  template <typename I>
  FACET_LANE_INLINE static std::size_t level_at(const I& level, int k) noexcept {
    return static_cast<std::size_t>(level[k]);
  }

  // A level's texel; with kBorder, the border colour at index −1.
  template <bool kBorder>
  FACET_LANE_INLINE simd::F4 texel(const glm::vec4* level, int index) const noexcept {
    if (kBorder && index < 0) return border_;
    return detail::lanes_of(level[index]);
  }

  // detail::lod_from_rho2 in lanes (std::log2, and the piecewise-linear log2 of values without
  // an exponent to read, lane by lane).
  template <typename V>
  FACET_LANE_INLINE V lod_lanes(V rho2, float bias, unsigned live) const noexcept {
    using I = simd::Mask<V>;
    V log2{};
    if (sampler_.lod_log2 == LodLog2::kExact) {
      for (unsigned m = live; m != 0; m &= m - 1) {
        const int i = __builtin_ctz(m);
        log2[i] = std::log2(rho2[i]);
      }
    } else {
      const I bits = simd::detail::bits(rho2);
      const I exponent = (bits >> 23) & 0xff;
      const V mantissa = simd::detail::from_bits((bits & 0x007fffff) | 0x3f800000);
      log2 = simd::detail::to_float(exponent - 127) + (mantissa - 1.0f);
      // Zero, subnormal, infinite, NaN or negative: not a positive normal float.
      unsigned odd = simd::lane_bits((exponent == 0) | (exponent == 0xff) | (bits < 0)) & live;
      for (; odd != 0; odd &= odd - 1) {
        const int i = __builtin_ctz(odd);
        log2[i] = detail::piecewise_linear_log2(rho2[i]);
      }
    }
    const V log2_rho = 0.5f * log2;
    const float total_bias = std::clamp(sampler_.lod_bias + bias, -kMaxLodBias, kMaxLodBias);
    const V lambda = log2_rho + total_bias;
    const V lo = V{} + sampler_.min_lod, hi = V{} + sampler_.max_lod;
    const V clamped = simd::select(lambda < lo, lo, simd::select(hi < lambda, hi, lambda));
    return simd::select(lambda != lambda, lo, clamped);  // NaN: the min LOD
  }

  // detail::choose_levels in lanes.
  template <typename V>
  FACET_LANE_INLINE void choose_lanes(V lambda, simd::Mask<V>& first, simd::Mask<V>& second,
                                      V& weight, simd::Mask<V>& linear) const noexcept {
    using I = simd::Mask<V>;
    const I base = I{} + base_, last = I{} + last_;
    const I magnified = !(lambda > switch_over_);
    const I all = I{} - 1;
    const TextureFilter min = sampler_.min_filter;
    const bool mag_linear = sampler_.mag_filter == TextureFilter::kLinear;
    const V limit = V{} + static_cast<float>(last_ - base_ + 1);
    lambda = simd::select(limit < lambda, limit, lambda);  // std::min(λ, q − base + 1)
    bool min_linear = false;
    first = base;
    second = base;
    weight = V{};
    switch (min) {
      case TextureFilter::kNearest:
      case TextureFilter::kLinear:
        min_linear = min == TextureFilter::kLinear;
        break;
      case TextureFilter::kNearestMipmapNearest:
      case TextureFilter::kLinearMipmapNearest: {
        min_linear = min == TextureFilter::kLinearMipmapNearest;
        // ⌈λ + ½⌉ (λ + ½ > ½ here): the truncation, one more where it was below.
        const V x = lambda + 0.5f;
        const I t = simd::detail::truncate(x);
        const I up = t - (simd::detail::to_float(t) < x);
        const I d = lambda <= 0.5f ? base : base + up - 1;
        first = last < d ? last : d;  // std::min(d, q)
        break;
      }
      case TextureFilter::kNearestMipmapLinear:
      case TextureFilter::kLinearMipmapLinear: {
        min_linear = min == TextureFilter::kLinearMipmapLinear;
        const I past = lambda >= static_cast<float>(last_ - base_);
        // ⌊λ⌋ (λ > c ≥ 0 here, so the truncation).
        const V whole = simd::detail::to_float(simd::detail::truncate(lambda));
        const I d1 = base + simd::detail::truncate(whole);
        first = past ? last : d1;
        second = past ? last : d1 + 1;
        weight = simd::select(past, V{}, lambda - whole);
        break;
      }
    }
    first = magnified ? base : first;
    second = magnified ? base : second;
    weight = simd::select(magnified, V{}, weight);
    linear = magnified ? (mag_linear ? all : I{}) : (min_linear ? all : I{});
  }

  // detail::floor_index in lanes: floor(clamp(u, ±2³⁰)) as integers (truncation, then one less
  // where that rounded up; exact, since every float from 2²³ up is an integer).
  template <typename V>
  FACET_LANE_INLINE static simd::Mask<V> floor_index(V u) noexcept {
    constexpr float kLimit = 1073741824.0f;
    const V c = simd::select(u < -kLimit, V{} - kLimit, simd::select(kLimit < u, V{} + kLimit, u));
    const simd::Mask<V> i = simd::detail::truncate(c);
    return i + (simd::detail::to_float(i) > c);  // a true comparison is −1
  }
  // std::floor in lanes (values from 2²³ up, infinities and NaN are their own floor).
  template <typename V>
  FACET_LANE_INLINE static V floor(V x) noexcept {
    const V t = simd::detail::to_float(simd::detail::truncate(x));
    const V whole = simd::select(t > x, t - 1.0f, t);
    const V magnitude = simd::detail::from_bits(simd::detail::bits(x) & 0x7fffffff);
    return simd::select(magnitude < 8388608.0f, whole, x);
  }
  // detail::wrap in lanes: power-of-two sides in lanes, others lane by lane.
  template <typename I>
  FACET_LANE_INLINE I wrap_lanes(I i, I n, TextureWrap mode) const noexcept {
    switch (mode) {
      case TextureWrap::kRepeat:
        if (power_of_two_) return i & (n - 1);
        break;
      case TextureWrap::kMirroredRepeat:
        if (power_of_two_) {
          const I m = i & (2 * n - 1);
          return m < n ? m : 2 * n - 1 - m;
        }
        break;
      case TextureWrap::kClampToEdge: {
        const I top = n - 1;
        return i < 0 ? I{} : (top < i ? top : i);
      }
      case TextureWrap::kClampToBorder:
        return (i >= 0) & (i < n) ? i : I{} - 1;
      case TextureWrap::kClamp:  // not sampled in lanes (accepts)
        break;
    }
    for (int k = 0; k < static_cast<int>(sizeof(I) / sizeof(i[0])); ++k)
      i[k] = detail::wrap(i[k], n[k], mode);
    return i;
  }

  const Texture* texture_;
  Sampler sampler_;
  int base_ = 0, last_ = 0;
  float switch_over_ = 0;
  float width_ = 1, height_ = 1;
  simd::F4 border_{};
  int width0_ = 1, height0_ = 1;  // level 0's sides
  std::array<const glm::vec4*, kLevels> texels_{};
  bool power_of_two_ = true, border_mode_ = false;
};

}  // namespace facet::pipeline
