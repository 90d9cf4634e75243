// Sampling a 2D texture for lanes of fragments (simd::F4 or simd::F8 at once): a lane shader's
// counterpart of texture_grad (sampler.hpp).
//
// The derivatives' scaling and ρ² are lane arithmetic; λ, the choice of levels and the fetch
// with its bilinear blends run per lane through the very functions the fragment-at-a-time
// sampler calls (sampler.hpp's detail), so every lane's texel is the one texture_grad returns for
// that fragment, bit for bit. The sampler is prepared once per draw: the levels it may read, the
// border colour in the texture's format, the switch-over point.
#pragma once

#include <array>
#include <vector>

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
  // comparison. Others (1D, 3D, cube maps, shadow maps) go fragment by fragment.
  static bool accepts(const Texture& texture, const Sampler& sampler) noexcept {
    return texture.target() == TextureTarget::k2d && texture.level_count() > 0 && !sampler.compare;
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
    for (int l = 0; l < count && l < kLevels; ++l) {
      const TextureLevel& level = texture.level(l);
      widths_[static_cast<std::size_t>(l)] = level.width;
      heights_[static_cast<std::size_t>(l)] = level.height;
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
    // query_lod's ρ²: the derivatives scaled by the base level's size (a 2D texture's depth
    // scale is 0), the larger squared length (glm::dot's order, std::max's choice).
    const V sx = ddx[0] * width_, tx = ddx[1] * height_, rx = ddx[2] * 0.0f;
    const V sy = ddy[0] * width_, ty = ddy[1] * height_, ry = ddy[2] * 0.0f;
    const V lx = sx * sx + tx * tx + rx * rx, ly = sy * sy + ty * ty + ry * ry;
    const V rho2 = simd::select(lx < ly, ly, lx);
    constexpr int kW = simd::kWidth<V>;
    using I = simd::Mask<V>;
    // texture_lod's choice of levels, lane by lane.
    I first{}, second{};
    V weight{};
    unsigned linear = 0, blended = 0;
    for (unsigned m = live; m != 0; m &= m - 1) {
      const int i = __builtin_ctz(m);
      const float lambda = detail::lod_from_rho2(sampler_, rho2[i], bias);
      const detail::LevelChoice c =
          detail::choose_levels(sampler_, base_, last_, switch_over_, lambda);
      first[i] = c.first;
      second[i] = c.second;
      weight[i] = c.weight;
      linear |= c.linear ? 1u << i : 0u;
      blended |= c.weight != 0 ? 1u << i : 0u;
    }
    std::array<simd::F4, kW> texels{};
    if (linear != 0 && linear != live) {
      // Lanes magnified and minified by different filters: one at a time.
      for (unsigned m = live; m != 0; m &= m - 1) {
        const int i = __builtin_ctz(m);
        const auto k = static_cast<std::size_t>(i);
        const simd::F4 t1 = at(first[i], s[i], t[i], (linear >> i) & 1);
        texels[k] = weight[i] == 0
                        ? t1
                        : detail::lerp(t1, at(second[i], s[i], t[i], (linear >> i) & 1), weight[i]);
      }
      return detail::transpose_texels<V>(texels);
    }
    fetch<V>(first, s, t, linear != 0, live, texels);
    if (blended != 0) {
      std::array<simd::F4, kW> next{};
      fetch<V>(second, s, t, linear != 0, blended, next);
      for (; blended != 0; blended &= blended - 1) {
        const auto i = static_cast<std::size_t>(__builtin_ctz(blended));
        texels[i] = detail::lerp(texels[i], next[i], weight[static_cast<int>(i)]);
      }
    }
    return detail::transpose_texels<V>(texels);
  }

 private:
  static constexpr int kLevels = 16;  // 1 + log2 Texture::kMaxSize, and one to spare

  // detail::sample_2d in lanes, for the lanes set in `live`, each at its own level: the texel
  // coordinates, their floors and fractions and the wrap in lanes, the texel loads and the
  // blends (with each lane's fractions, as sample_2d blends them) lane by lane.
  template <typename V>
  FACET_LANE_INLINE void fetch(const simd::Mask<V>& level, V s, V t, bool linear, unsigned live,
                               std::array<simd::F4, simd::kWidth<V>>& out) const noexcept {
    using I = simd::Mask<V>;
    constexpr int kW = simd::kWidth<V>;
    I w{}, h{};
    for (int i = 0; i < kW; ++i) {
      w[i] = widths_[static_cast<std::size_t>(level[i])];
      h[i] = heights_[static_cast<std::size_t>(level[i])];
    }
    const V u = s * simd::detail::to_float(w), v = t * simd::detail::to_float(h);
    if (!linear) {
      const I i = wrap_lanes(floor_index(u), w, sampler_.wrap_s);
      const I j = wrap_lanes(floor_index(v), h, sampler_.wrap_t);
      const I index = j * w + i;
      const I outside = (i < 0) | (j < 0);
      for (; live != 0; live &= live - 1) {
        const int k = __builtin_ctz(live);
        out[static_cast<std::size_t>(k)] = texel(level[k], index[k], outside[k]);
      }
      return;
    }
    const V uu = u - 0.5f, vv = v - 0.5f;
    const I i = floor_index(uu), j = floor_index(vv);
    const V fx = uu - floor(uu), fy = vv - floor(vv);
    const I i0 = wrap_lanes(i, w, sampler_.wrap_s), i1 = wrap_lanes(i + 1, w, sampler_.wrap_s);
    const I j0 = wrap_lanes(j, h, sampler_.wrap_t), j1 = wrap_lanes(j + 1, h, sampler_.wrap_t);
    const I row0 = j0 * w, row1 = j1 * w;
    const I out_i0 = i0 < 0, out_i1 = i1 < 0, out_j0 = j0 < 0, out_j1 = j1 < 0;
    for (; live != 0; live &= live - 1) {
      const int k = __builtin_ctz(live);
      const int l = level[k];
      const simd::F4 bottom = detail::lerp(texel(l, row0[k] + i0[k], out_i0[k] | out_j0[k]),
                                           texel(l, row0[k] + i1[k], out_i1[k] | out_j0[k]), fx[k]);
      const simd::F4 top = detail::lerp(texel(l, row1[k] + i0[k], out_i0[k] | out_j1[k]),
                                        texel(l, row1[k] + i1[k], out_i1[k] | out_j1[k]), fx[k]);
      out[static_cast<std::size_t>(k)] = detail::lerp(bottom, top, fy[k]);
    }
  }

  simd::F4 texel(int level, int index, int outside) const noexcept {
    if (border_mode_ && outside) return border_;
    return detail::lanes_of(texels_[static_cast<std::size_t>(level)][index]);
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
    }
    for (int k = 0; k < static_cast<int>(sizeof(I) / sizeof(i[0])); ++k)
      i[k] = detail::wrap(i[k], n[k], mode);
    return i;
  }

  simd::F4 at(int level, float s, float t, bool linear) const noexcept {
    return detail::sample_2d(texture_->level(level), sampler_.wrap_s, sampler_.wrap_t, s, t, linear,
                             border_);
  }

  const Texture* texture_;
  Sampler sampler_;
  int base_ = 0, last_ = 0;
  float switch_over_ = 0;
  float width_ = 1, height_ = 1;
  simd::F4 border_{};
  std::array<int, kLevels> widths_{}, heights_{};
  std::array<const glm::vec4*, kLevels> texels_{};
  bool power_of_two_ = true, border_mode_ = false;
};

}  // namespace facet::pipeline
