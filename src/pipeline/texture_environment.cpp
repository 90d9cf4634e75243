// The fixed-function texture functions.
#include "facet/pipeline/texture_environment.hpp"

#include <glm/common.hpp>

#include "facet/pipeline/cube_map.hpp"

namespace facet::pipeline {

std::optional<TextureFunction> parse_texture_function(std::string_view name) {
  if (name == "modulate") return TextureFunction::kModulate;
  if (name == "decal") return TextureFunction::kDecal;
  if (name == "blend") return TextureFunction::kBlend;
  if (name == "replace") return TextureFunction::kReplace;
  if (name == "add") return TextureFunction::kAdd;
  return std::nullopt;
}

glm::vec4 apply_texture_function(TextureFunction function, TextureFormat format, glm::vec4 cf,
                                 glm::vec4 ct, glm::vec4 cc) noexcept {
  const bool luminance = format == TextureFormat::kL8 || format == TextureFormat::kLa8;
  const bool has_alpha = format != TextureFormat::kL8 && format != TextureFormat::kRgb8;
  const glm::vec3 f(cf), t(ct);
  // Every function but REPLACE and DECAL multiplies the alphas where the texel has one.
  const float product_alpha = has_alpha ? cf.a * ct.a : cf.a;
  switch (function) {
    case TextureFunction::kReplace:
      return {t, has_alpha ? ct.a : cf.a};
    case TextureFunction::kModulate:
      return {f * t, product_alpha};
    case TextureFunction::kDecal:
      if (luminance) return cf;
      return {has_alpha ? glm::mix(f, t, ct.a) : t, cf.a};
    case TextureFunction::kBlend:
      return {f * (1.0f - t) + glm::vec3(cc) * t, product_alpha};
    case TextureFunction::kAdd:
      return {glm::min(f + t, glm::vec3(1)), product_alpha};
  }
  return cf;
}

glm::vec4 unit_texel(const TextureUnit& unit, glm::vec4 strq, glm::vec4 ddx,
                     glm::vec4 ddy) noexcept {
  // The divided coordinates at the fragment and at its neighbours across the quad; their
  // differences are the derivatives of the divided coordinates.
  const glm::vec4 px = strq + ddx, py = strq + ddy;
  glm::vec3 p = glm::vec3(strq), dx = glm::vec3(px) - p, dy = glm::vec3(py) - p;
  if (strq.q != 1 || px.q != 1 || py.q != 1) {
    p /= strq.q;
    dx = glm::vec3(px) / px.q - p;
    dy = glm::vec3(py) / py.q - p;
  }
  if (unit.texture->target() == TextureTarget::kCubeMap)
    return texture_cube(*unit.texture, unit.sampler, glm::vec3(strq), glm::vec3(ddx),
                        glm::vec3(ddy));
  return texture_grad(*unit.texture, unit.sampler, p, dx, dy);
}

}  // namespace facet::pipeline
