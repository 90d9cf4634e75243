// Sampling textures: wrap, filter and level of detail.
#include "facet/pipeline/sampler.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/pipeline/blend.hpp"

namespace facet::pipeline {

namespace {

bool is_mipmapped(TextureFilter f) noexcept {
  return f != TextureFilter::kNearest && f != TextureFilter::kLinear;
}

}  // namespace

namespace detail {

glm::vec4 border_of(TextureFormat format, glm::vec4 c) noexcept {
  switch (format) {
    case TextureFormat::kRgb8:
      return {c.r, c.g, c.b, 1};
    case TextureFormat::kL8:
      return {c.r, c.r, c.r, 1};
    case TextureFormat::kLa8:
      return {c.r, c.r, c.r, c.a};
    case TextureFormat::kA8:
      return {0, 0, 0, c.a};
    case TextureFormat::kI8:
      return {c.r, c.r, c.r, c.r};
    case TextureFormat::kRgba8:
    case TextureFormat::kRgba32f:
      break;
  }
  return c;
}

// log2 x read off the float's bits as e + (m − 1), x = m·2^e: the chord of log2 between powers
// of two. Zero gives −∞, as log2 does; x is never negative here.
float piecewise_linear_log2(float x) noexcept {
  if (!(x > 0)) return x == 0 ? -INFINITY : NAN;
  if (!std::isnormal(x)) return std::log2(x);  // infinite or subnormal: no exponent to read
  const auto bits = std::bit_cast<std::uint32_t>(x);
  const int e = static_cast<int>(bits >> 23) - 127;
  const float m = std::bit_cast<float>((bits & 0x007fffffu) | 0x3f800000u);  // in [1, 2)
  return static_cast<float>(e) + (m - 1);
}

}  // namespace detail

namespace {

using detail::floor_index;
using detail::wrap;

// One level's texel at (s, t, r) by NEAREST or LINEAR (GL 2.1 §3.8.8) in D dimensions:
// u = s·width; NEAREST takes texel floor(u), LINEAR blends floor(u − ½) and the next by the
// fraction of u − ½ (2D: first along s on both rows, then along t). 2D textures without depth
// comparison take detail::sample_2d, the same steps.
template <int D>
glm::vec4 sample_level(const TextureLevel& level, const Sampler& sampler, glm::vec3 str,
                       bool linear, const glm::vec4& border) noexcept {
  const int size[3] = {level.width, level.height, level.depth};
  const TextureWrap modes[3] = {sampler.wrap_s, sampler.wrap_t, sampler.wrap_r};
  int i0[3] = {0, 0, 0}, i1[3] = {0, 0, 0};
  float frac[3] = {0, 0, 0};
  bool outside = false;  // some index is the border's
  for (int k = 0; k < D; ++k) {
    const float u = detail::wrap_coordinate(str[k], modes[k]) * static_cast<float>(size[k]);
    if (linear) {
      const float v = u - 0.5f;
      const int i = floor_index(v);
      frac[k] = v - std::floor(v);
      i0[k] = wrap(i, size[k], modes[k]);
      i1[k] = wrap(i + 1, size[k], modes[k]);
      outside = outside || i0[k] < 0 || i1[k] < 0;
    } else {
      i0[k] = detail::wrap_nearest(floor_index(u), size[k], modes[k]);
      outside = outside || i0[k] < 0;
    }
  }
  const std::size_t w = static_cast<std::size_t>(level.width);
  const std::size_t plane = w * static_cast<std::size_t>(level.height);
  const glm::vec4* texels = level.texels.data();
  const float reference = D < 3 ? str[D] : 0;
  auto texel = [&](int i, int j, int l) -> glm::vec4 {
    const glm::vec4 t = outside && (i < 0 || j < 0 || l < 0)
                            ? border
                            : texels[static_cast<std::size_t>(l) * plane +
                                     static_cast<std::size_t>(j) * w + static_cast<std::size_t>(i)];
    if (!sampler.compare) return t;
    return glm::vec4(compare(*sampler.compare, reference, t.r) ? 1.0f : 0.0f);
  };
  if (!linear) return texel(i0[0], i0[1], i0[2]);
  const auto lerp = [](const glm::vec4& a, const glm::vec4& b, float f) {
    return (1 - f) * a + f * b;
  };
  if constexpr (D == 1) {
    return lerp(texel(i0[0], 0, 0), texel(i1[0], 0, 0), frac[0]);
  } else if constexpr (D == 2) {
    const glm::vec4 bottom = lerp(texel(i0[0], i0[1], 0), texel(i1[0], i0[1], 0), frac[0]);
    const glm::vec4 top = lerp(texel(i0[0], i1[1], 0), texel(i1[0], i1[1], 0), frac[0]);
    return lerp(bottom, top, frac[1]);
  } else {
    glm::vec4 layer[2];
    for (int c = 0; c < 2; ++c) {
      const int l = c ? i1[2] : i0[2];
      const glm::vec4 bottom = lerp(texel(i0[0], i0[1], l), texel(i1[0], i0[1], l), frac[0]);
      const glm::vec4 top = lerp(texel(i0[0], i1[1], l), texel(i1[0], i1[1], l), frac[0]);
      layer[c] = lerp(bottom, top, frac[1]);
    }
    return lerp(layer[0], layer[1], frac[2]);
  }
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
  if (name == "clamp") return TextureWrap::kClamp;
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
  return detail::lod_from_rho2(sampler, std::max(glm::dot(dx, dx), glm::dot(dy, dy)), bias);
}

glm::vec4 texture_lod(const Texture& texture, const Sampler& sampler, glm::vec3 str, float lambda,
                      CubeFace face) noexcept {
  if (texture.target() != TextureTarget::kCubeMap) face = CubeFace::kPositiveX;
  const int count = texture.level_count(face);
  if (count == 0) return {0, 0, 0, 1};
  const int dims = dimensions_of(texture.target());
  const glm::vec4 border = detail::border_of(texture.format(), sampler.border_color);
  const int base = std::clamp(sampler.base_level, 0, count - 1);
  const int q = std::max(base, std::min(sampler.max_level, count - 1));
  auto at = [&](int level, bool linear) {
    const TextureLevel& l = texture.level(level, face);
    if (dims == 2 && !sampler.compare) {
      return detail::vec4_of(detail::sample_2d(l, sampler.wrap_s, sampler.wrap_t, str.s, str.t,
                                               linear, detail::lanes_of(border)));
    }
    if (dims == 2) return sample_level<2>(l, sampler, str, linear, border);
    if (dims == 1) return sample_level<1>(l, sampler, str, linear, border);
    return sample_level<3>(l, sampler, str, linear, border);
  };
  const detail::LevelChoice c =
      detail::choose_levels(sampler, base, q, detail::switch_over(sampler), lambda);
  const glm::vec4 t1 = at(c.first, c.linear);
  return c.weight == 0 ? t1 : (1 - c.weight) * t1 + c.weight * at(c.second, c.linear);
}

}  // namespace facet::pipeline
