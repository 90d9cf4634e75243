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

#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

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

enum class TextureWrap : std::uint8_t { kRepeat, kMirroredRepeat, kClampToEdge, kClampToBorder };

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

inline glm::vec4 texture_grad(const Texture& texture, const Sampler& sampler, glm::vec3 str,
                              glm::vec3 ddx, glm::vec3 ddy, float bias = 0) noexcept {
  return texture_lod(texture, sampler, str, query_lod(texture, sampler, ddx, ddy, bias));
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

}  // namespace facet::pipeline
