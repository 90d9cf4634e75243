// Sampling textures: wrap, filter and level of detail.
#include "facet/pipeline/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::pipeline {

namespace {

bool is_mipmapped(TextureFilter f) noexcept {
  return f != TextureFilter::kNearest && f != TextureFilter::kLinear;
}

// The texel index a wrap mode gives index i on a side of n texels; −1 for the border.
int wrap(int i, int n, TextureWrap mode) noexcept {
  switch (mode) {
    case TextureWrap::kRepeat:
      return ((i % n) + n) % n;
    case TextureWrap::kMirroredRepeat: {
      const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
      return m < n ? m : 2 * n - 1 - m;
    }
    case TextureWrap::kClampToEdge:
      return std::clamp(i, 0, n - 1);
    case TextureWrap::kClampToBorder:
      break;
  }
  return i >= 0 && i < n ? i : -1;
}

// floor(u) as an int, with u kept where the conversion is defined (any texel index past ±2³⁰
// wraps or clamps like one at ±2³⁰ would, to within the float's precision there).
int floor_index(float u) noexcept {
  constexpr float kLimit = 1073741824.0f;
  return static_cast<int>(std::floor(std::clamp(u, -kLimit, kLimit)));
}

// The border colour as the texture's format stores a colour (GL converts it to the base format).
glm::vec4 border_of(TextureFormat format, glm::vec4 c) noexcept {
  switch (format) {
    case TextureFormat::kRgb8:
      return {c.r, c.g, c.b, 1};
    case TextureFormat::kL8:
      return {c.r, c.r, c.r, 1};
    case TextureFormat::kLa8:
      return {c.r, c.r, c.r, c.a};
    case TextureFormat::kRgba8:
    case TextureFormat::kRgba32f:
      break;
  }
  return c;
}

// One level's texel at (s, t, r) by NEAREST or LINEAR (GL 2.1 §3.8.8): u = s·width; NEAREST
// takes texel floor(u), LINEAR blends floor(u − ½) and the next by the fraction of u − ½.
glm::vec4 sample_level(const TextureLevel& level, const Sampler& sampler, int dims, glm::vec3 str,
                       bool linear, glm::vec4 border) noexcept {
  const int size[3] = {level.width, level.height, level.depth};
  const TextureWrap modes[3] = {sampler.wrap_s, sampler.wrap_t, sampler.wrap_r};
  int index[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  float frac[3] = {0, 0, 0};
  for (int k = 0; k < dims; ++k) {
    const float u = str[k] * static_cast<float>(size[k]);
    if (linear) {
      const float v = u - 0.5f;
      const int i = floor_index(v);
      frac[k] = v - std::floor(v);
      index[k][0] = wrap(i, size[k], modes[k]);
      index[k][1] = wrap(i + 1, size[k], modes[k]);
    } else {
      index[k][0] = wrap(floor_index(u), size[k], modes[k]);
    }
  }
  auto texel = [&](int i, int j, int l) {
    return i < 0 || j < 0 || l < 0 ? border : level.at(i, j, l);
  };
  if (!linear) return texel(index[0][0], index[1][0], index[2][0]);
  glm::vec4 sum{0};
  const int corners = 1 << dims;
  for (int c = 0; c < corners; ++c) {
    float w = 1;
    int at[3] = {0, 0, 0};
    for (int k = 0; k < dims; ++k) {
      const int bit = (c >> k) & 1;
      at[k] = index[k][bit];
      w *= bit ? frac[k] : 1 - frac[k];
    }
    if (w != 0) sum += w * texel(at[0], at[1], at[2]);
  }
  return sum;
}

// log2 x read off the float's bits as e + (m − 1), x = m·2^e: the chord of log2 between powers
// of two. Zero gives −∞, as log2 does; x is never negative here.
float piecewise_linear_log2(float x) noexcept {
  if (!(x > 0)) return x == 0 ? -INFINITY : NAN;
  int e = 0;
  const float m = 2 * std::frexp(x, &e);  // frexp gives x = (m/2)·2^e with m/2 in [½, 1)
  return static_cast<float>(e - 1) + (m - 1);
}

}  // namespace

int dimensions_of(TextureTarget target) noexcept {
  switch (target) {
    case TextureTarget::k1d:
      return 1;
    case TextureTarget::k3d:
      return 3;
    case TextureTarget::k2d:
    case TextureTarget::kCubeMap:
      break;
  }
  return 2;
}

std::optional<TextureFilter> parse_texture_filter(std::string_view name) {
  if (name == "nearest") return TextureFilter::kNearest;
  if (name == "linear") return TextureFilter::kLinear;
  if (name == "nearest-mipmap-nearest") return TextureFilter::kNearestMipmapNearest;
  if (name == "linear-mipmap-nearest") return TextureFilter::kLinearMipmapNearest;
  if (name == "nearest-mipmap-linear") return TextureFilter::kNearestMipmapLinear;
  if (name == "linear-mipmap-linear") return TextureFilter::kLinearMipmapLinear;
  return std::nullopt;
}

std::optional<TextureWrap> parse_texture_wrap(std::string_view name) {
  if (name == "repeat") return TextureWrap::kRepeat;
  if (name == "mirrored-repeat") return TextureWrap::kMirroredRepeat;
  if (name == "clamp-to-edge") return TextureWrap::kClampToEdge;
  if (name == "clamp-to-border") return TextureWrap::kClampToBorder;
  return std::nullopt;
}

std::optional<Sampler> sampler_for_filtering(std::string_view name) {
  Sampler s;
  if (name == "nearest") {
    s.min_filter = s.mag_filter = TextureFilter::kNearest;
  } else if (name == "bilinear") {
    s.min_filter = s.mag_filter = TextureFilter::kLinear;
  } else if (name == "trilinear") {
    s.min_filter = TextureFilter::kLinearMipmapLinear;
    s.mag_filter = TextureFilter::kLinear;
  } else {
    return std::nullopt;
  }
  return s;
}

void Sampler::validate() const {
  auto fail = [](const std::string& what) {
    throw Error(ErrorKind::kInvalidArgument, "sampler: " + what);
  };
  if (is_mipmapped(mag_filter)) fail("the magnification filter is NEAREST or LINEAR");
  if (base_level < 0) fail("base level " + std::to_string(base_level) + " is negative");
  if (max_level < base_level)
    fail("max level " + std::to_string(max_level) + " is below the base level " +
         std::to_string(base_level));
  if (!(min_lod <= max_lod)) fail("min LOD is above max LOD");
}

float query_lod(const Texture& texture, const Sampler& sampler, glm::vec3 ddx, glm::vec3 ddy,
                float bias) noexcept {
  const int dims = dimensions_of(texture.target());
  const int base = std::max(0, sampler.base_level);
  const glm::vec3 size{static_cast<float>(std::max(1, texture.width() >> base)),
                       dims >= 2 ? static_cast<float>(std::max(1, texture.height() >> base)) : 0,
                       dims >= 3 ? static_cast<float>(std::max(1, texture.depth() >> base)) : 0};
  const glm::vec3 dx = ddx * size, dy = ddy * size;
  const float rho2 = std::max(glm::dot(dx, dx), glm::dot(dy, dy));
  const float log2_rho = sampler.lod_log2 == LodLog2::kExact ? 0.5f * std::log2(rho2)
                                                             : 0.5f * piecewise_linear_log2(rho2);
  const float total_bias = std::clamp(sampler.lod_bias + bias, -kMaxLodBias, kMaxLodBias);
  const float lambda = log2_rho + total_bias;
  if (std::isnan(lambda)) return sampler.min_lod;
  return std::clamp(lambda, sampler.min_lod, sampler.max_lod);
}

glm::vec4 texture_lod(const Texture& texture, const Sampler& sampler, glm::vec3 str, float lambda,
                      CubeFace face) noexcept {
  if (texture.target() != TextureTarget::kCubeMap) face = CubeFace::kPositiveX;
  const int count = texture.level_count(face);
  if (count == 0) return {0, 0, 0, 1};
  const int dims = dimensions_of(texture.target());
  const glm::vec4 border = border_of(texture.format(), sampler.border_color);
  const int base = std::clamp(sampler.base_level, 0, count - 1);
  const int q = std::max(base, std::min(sampler.max_level, count - 1));
  auto at = [&](int level, bool linear) {
    return sample_level(texture.level(level, face), sampler, dims, str, linear, border);
  };

  const TextureFilter min = sampler.min_filter;
  const bool mag_linear = sampler.mag_filter == TextureFilter::kLinear;
  const float c = mag_linear && (min == TextureFilter::kNearestMipmapNearest ||
                                 min == TextureFilter::kNearestMipmapLinear)
                      ? 0.5f
                      : 0.0f;
  if (!(lambda > c)) return at(base, mag_linear);
  // λ past the last level selects it under every rule below; keeping it small keeps the level
  // arithmetic in range.
  lambda = std::min(lambda, static_cast<float>(q - base + 1));
  switch (min) {
    case TextureFilter::kNearest:
    case TextureFilter::kLinear:
      return at(base, min == TextureFilter::kLinear);
    case TextureFilter::kNearestMipmapNearest:
    case TextureFilter::kLinearMipmapNearest: {
      const bool linear = min == TextureFilter::kLinearMipmapNearest;
      const int d = lambda <= 0.5f ? base : base + static_cast<int>(std::ceil(lambda + 0.5f)) - 1;
      return at(std::min(d, q), linear);
    }
    case TextureFilter::kNearestMipmapLinear:
    case TextureFilter::kLinearMipmapLinear: {
      const bool linear = min == TextureFilter::kLinearMipmapLinear;
      if (lambda >= static_cast<float>(q - base)) return at(q, linear);
      const float whole = std::floor(lambda);
      const int d1 = base + static_cast<int>(whole);
      const float f = lambda - whole;
      const glm::vec4 t1 = at(d1, linear);
      return f == 0 ? t1 : (1 - f) * t1 + f * at(d1 + 1, linear);
    }
  }
  return at(base, false);
}

}  // namespace facet::pipeline
