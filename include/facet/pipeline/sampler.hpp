// Sampler — how a shader reads a texture (texture.hpp): the wrap modes, the magnification and
// minification filters, and the level of detail, as GL defines them (GL 2.1 §3.8.8–3.8.9).
//
//   coordinates (s, t, r) → λ from their screen-space derivatives → magnify or minify → level(s)
//   → texel coordinates u = s·width … → wrap → nearest texel or the 2×2(×2) linear blend
//
// The functions take GLSL's names: texture_grad (textureGrad), texture_lod (textureLod) and
// query_lod (textureQueryLod's λ). Cube maps take a direction and pick the face first
// (cube_map.hpp). One departure from GL: a mipmapped filter on a texture whose chain is
// incomplete samples the levels it has instead of disabling the texture.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/core/lanes.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/texture.hpp"

namespace facet::pipeline {

enum class TextureFilter : std::uint8_t {
  kNearest,
  kLinear,
  kNearestMipmapNearest,
  kLinearMipmapNearest,
  kNearestMipmapLinear,
  kLinearMipmapLinear
};

// kClamp is GL 1.x's GL_CLAMP: the coordinate clamped to [0, 1], so that LINEAR blends the edge
// texels with the border colour there (NEAREST stays on the edge texels).
enum class TextureWrap : std::uint8_t {
  kRepeat,
  kMirroredRepeat,
  kClampToEdge,
  kClampToBorder,
  kClamp
};

// How λ's logarithm is taken: exactly, λ = log2 ρ as GL specifies, or as llvmpipe takes it,
// ½·log2(ρ²) with log2 read off the float's bits, e + (m − 1) for ρ² = m·2^e (1 ≤ m < 2): exact at
// powers of two and at most 0.043 low between them (half of the piecewise-linear log's 0.086).
enum class LodLog2 : std::uint8_t { kExact, kPiecewiseLinear };

struct Sampler {
  TextureFilter min_filter = TextureFilter::kNearestMipmapLinear;  // GL's defaults
  TextureFilter mag_filter = TextureFilter::kLinear;               // kNearest or kLinear
  TextureWrap wrap_s = TextureWrap::kRepeat;
  TextureWrap wrap_t = TextureWrap::kRepeat;
  TextureWrap wrap_r = TextureWrap::kRepeat;
  glm::vec4 border_color{0, 0, 0, 0};
  float lod_bias = 0;  // GL_TEXTURE_LOD_BIAS, added to the shader's bias
  float min_lod = -1000, max_lod = 1000;
  int base_level = 0, max_level = 1000;
  LodLog2 lod_log2 = LodLog2::kExact;
  // A depth texture's comparison (GL_TEXTURE_COMPARE_MODE = COMPARE_REF_TO_TEXTURE): each texel
  // fetched becomes 1 where func(reference, texel depth in red) passes and 0 where it fails,
  // before filtering, so LINEAR weighs four comparisons (percentage-closer filtering). The
  // reference is the coordinate after the texture's own: r for a 2D texture.
  std::optional<CompareFunc> compare;

  // Throws kInvalidArgument for a mipmapped magnification filter, a negative base level, a max
  // level below the base level or a min LOD above the max LOD.
  void validate() const;
};

// GL's bound on the summed biases (GL_MAX_TEXTURE_LOD_BIAS).
inline constexpr float kMaxLodBias = 16;

// λ for coordinates changing by ddx per pixel in x and by ddy in y: log2 of
// ρ = max(|∂(u, v, w)/∂x|, |∂(u, v, w)/∂y|), u = s·width (of the base level), v = t·height,
// w = r·depth (the logarithm as the sampler's lod_log2 says), plus the sampler's and the shader's
// bias, clamped to [min_lod, max_lod]. Only the texture's dimensions take part (a 2D texture
// ignores r). For a cube map give the derivatives of the face's (s, t) (cube_map.hpp).
float query_lod(const Texture& texture, const Sampler& sampler, glm::vec3 ddx, glm::vec3 ddy,
                float bias = 0) noexcept;

// The filtered texel at (s, t, r) for level of detail λ (already biased and clamped): the
// magnification filter on the base level when λ ≤ c (c = 0.5 for a linear magnification filter
// with a NEAREST_MIPMAP_* minification filter, else 0: GL 1.1 to 2.1's switch-over point, which
// keeps a minified texture from looking sharper than a magnified one; gallium drivers such as
// llvmpipe switch at 0 always), the minification filter otherwise.
// The texture must have its base level; a cube map samples `face` (texture_cube picks it).
glm::vec4 texture_lod(const Texture& texture, const Sampler& sampler, glm::vec3 str, float lambda,
                      CubeFace face = CubeFace::kPositiveX) noexcept;

// Whether λ can change what the sampler returns: not where both filters are the same (NEAREST or
// LINEAR both ways, which samples the base level alike magnified or minified), so a draw with
// such samplers alone needs no derivatives.
inline bool lod_matters(const Sampler& sampler) noexcept {
  return sampler.min_filter != sampler.mag_filter;
}

inline glm::vec4 texture_grad(const Texture& texture, const Sampler& sampler, glm::vec3 str,
                              glm::vec3 ddx, glm::vec3 ddy, float bias = 0) noexcept {
  const float lambda = lod_matters(sampler) ? query_lod(texture, sampler, ddx, ddy, bias) : 0.0f;
  return texture_lod(texture, sampler, str, lambda);
}

// GL's names in lower case with hyphens ("linear-mipmap-linear", "clamp-to-edge"); nullopt for
// anything else.
std::optional<TextureFilter> parse_texture_filter(std::string_view name);
std::optional<TextureWrap> parse_texture_wrap(std::string_view name);
// The usual filter pairs by name: "nearest" (NEAREST both ways), "bilinear" (LINEAR both ways),
// "trilinear" (LINEAR_MIPMAP_LINEAR, LINEAR); nullopt for anything else.
std::optional<Sampler> sampler_for_filtering(std::string_view name);

// The number of coordinates a target takes (1D: 1, 2D and cube faces: 2, 3D: 3).
int dimensions_of(TextureTarget target) noexcept;

// The pieces of sampling that fragment-at-a-time code (sampler.cpp) and lanes of fragments
// (sampler_lanes.hpp) share, so that both take the same IEEE operations in the same order.
namespace detail {

// i mod n in [0, n).
inline int modulo(int i, int n) noexcept {
  if ((n & (n - 1)) == 0) return i & (n - 1);  // a power of two (two's complement)
  const int m = i % n;
  return m < 0 ? m + n : m;
}

// The texel index a wrap mode gives index i on a side of n texels; −1 for the border.
inline int wrap(int i, int n, TextureWrap mode) noexcept {
  switch (mode) {
    case TextureWrap::kRepeat:
      return modulo(i, n);
    case TextureWrap::kMirroredRepeat: {
      const int m = modulo(i, 2 * n);
      return m < n ? m : 2 * n - 1 - m;
    }
    case TextureWrap::kClampToEdge:
      return std::clamp(i, 0, n - 1);
    case TextureWrap::kClampToBorder:
    case TextureWrap::kClamp:
      break;
  }
  return i >= 0 && i < n ? i : -1;
}

// The same for NEAREST's one texel: GL_CLAMP's coordinate s = 1 lands on the last texel.
inline int wrap_nearest(int i, int n, TextureWrap mode) noexcept {
  return mode == TextureWrap::kClamp ? std::clamp(i, 0, n - 1) : wrap(i, n, mode);
}

// The coordinate a wrap mode samples at: GL_CLAMP's clamped to [0, 1], the others as they are.
inline float wrap_coordinate(float s, TextureWrap mode) noexcept {
  return mode == TextureWrap::kClamp ? std::clamp(s, 0.0f, 1.0f) : s;
}

// floor(u) as an int, with u kept where the conversion is defined (any texel index past ±2³⁰
// wraps or clamps like one at ±2³⁰ would, to within the float's precision there).
inline int floor_index(float u) noexcept {
  constexpr float kLimit = 1073741824.0f;
  return static_cast<int>(std::floor(std::clamp(u, -kLimit, kLimit)));
}

// The border colour as the texture's format stores a colour (GL converts it to the base format).
glm::vec4 border_of(TextureFormat format, glm::vec4 c) noexcept;

// log2 x read off the float's bits (LodLog2::kPiecewiseLinear).
float piecewise_linear_log2(float x) noexcept;

inline simd::F4 lanes_of(const glm::vec4& v) noexcept {
  simd::F4 f;
  std::memcpy(&f, &v, sizeof f);
  return f;
}
inline glm::vec4 vec4_of(simd::F4 f) noexcept {
  glm::vec4 v;
  std::memcpy(&v, &f, sizeof v);
  return v;
}
inline simd::F4 lerp(simd::F4 a, simd::F4 b, float f) noexcept {
  return (1 - f) * a + f * b;
}

// One level of a 2D texture (or cube face) at (s, t) by NEAREST or LINEAR (GL 2.1 §3.8.8):
// u = s·width; NEAREST takes texel floor(u), LINEAR blends floor(u − ½) and the next by the
// fraction of u − ½, first along s on both rows, then along t. The texel as the four floats
// r, g, b, a.
inline simd::F4 sample_2d(const TextureLevel& level, TextureWrap wrap_s, TextureWrap wrap_t,
                          float s, float t, bool linear, simd::F4 border) noexcept {
  const int w = level.width, h = level.height;
  const float u = wrap_coordinate(s, wrap_s) * static_cast<float>(w);
  const float v = wrap_coordinate(t, wrap_t) * static_cast<float>(h);
  const glm::vec4* texels = level.texels.data();
  const auto at = [&](int i, int j) {
    return i < 0 || j < 0
               ? border
               : lanes_of(texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                                 static_cast<std::size_t>(i)]);
  };
  if (!linear)
    return at(wrap_nearest(floor_index(u), w, wrap_s), wrap_nearest(floor_index(v), h, wrap_t));
  const float uu = u - 0.5f, vv = v - 0.5f;
  const int i = floor_index(uu), j = floor_index(vv);
  const float fx = uu - std::floor(uu), fy = vv - std::floor(vv);
  const int i0 = wrap(i, w, wrap_s), i1 = wrap(i + 1, w, wrap_s);
  const int j0 = wrap(j, h, wrap_t), j1 = wrap(j + 1, h, wrap_t);
  const simd::F4 bottom = lerp(at(i0, j0), at(i1, j0), fx);
  const simd::F4 top = lerp(at(i0, j1), at(i1, j1), fx);
  return lerp(bottom, top, fy);
}

// The levels a λ (biased and clamped) samples, by texture_lod's rules below: `first` alone,
// or `first` and `second` blended by `weight` where the weight is not 0; `linear` is the
// filter within a level.
struct LevelChoice {
  int first = 0, second = 0;
  float weight = 0;
  bool linear = false;
};

// The switch-over point c (texture_lod).
inline float switch_over(const Sampler& sampler) noexcept {
  const TextureFilter min = sampler.min_filter;
  return sampler.mag_filter == TextureFilter::kLinear &&
                 (min == TextureFilter::kNearestMipmapNearest ||
                  min == TextureFilter::kNearestMipmapLinear)
             ? 0.5f
             : 0.0f;
}

// For levels base to q (q ≥ base) and switch-over point c.
inline LevelChoice choose_levels(const Sampler& sampler, int base, int q, float c,
                                 float lambda) noexcept {
  if (!(lambda > c)) return {base, base, 0, sampler.mag_filter == TextureFilter::kLinear};
  // λ past the last level selects it under every rule below; keeping it small keeps the level
  // arithmetic in range.
  lambda = std::min(lambda, static_cast<float>(q - base + 1));
  const TextureFilter min = sampler.min_filter;
  switch (min) {
    case TextureFilter::kNearest:
    case TextureFilter::kLinear:
      return {base, base, 0, min == TextureFilter::kLinear};
    case TextureFilter::kNearestMipmapNearest:
    case TextureFilter::kLinearMipmapNearest: {
      const bool linear = min == TextureFilter::kLinearMipmapNearest;
      const int d = lambda <= 0.5f ? base : base + static_cast<int>(std::ceil(lambda + 0.5f)) - 1;
      return {std::min(d, q), base, 0, linear};
    }
    case TextureFilter::kNearestMipmapLinear:
    case TextureFilter::kLinearMipmapLinear: {
      const bool linear = min == TextureFilter::kLinearMipmapLinear;
      if (lambda >= static_cast<float>(q - base)) return {q, q, 0, linear};
      const float whole = std::floor(lambda);
      const int d1 = base + static_cast<int>(whole);
      return {d1, d1 + 1, lambda - whole, linear};
    }
  }
  return {base, base, 0, false};
}

// The λ of query_lod from ρ², the larger squared length of the scaled derivatives.
inline float lod_from_rho2(const Sampler& sampler, float rho2, float bias) noexcept {
  const float log2_rho = sampler.lod_log2 == LodLog2::kExact ? 0.5f * std::log2(rho2)
                                                             : 0.5f * piecewise_linear_log2(rho2);
  const float total_bias = std::clamp(sampler.lod_bias + bias, -kMaxLodBias, kMaxLodBias);
  const float lambda = log2_rho + total_bias;
  if (std::isnan(lambda)) return sampler.min_lod;
  return std::clamp(lambda, sampler.min_lod, sampler.max_lod);
}

}  // namespace detail

}  // namespace facet::pipeline
