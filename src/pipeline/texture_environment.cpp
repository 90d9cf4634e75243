// The fixed-function texture functions.
#include "facet/pipeline/texture_environment.hpp"

#include <algorithm>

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
  const bool color = has_color(format), alpha = has_alpha(format);
  const bool intensity = format == TextureFormat::kI8;
  const glm::vec3 f(cf), t(ct);
  // Every function but REPLACE and DECAL multiplies the alphas where the texel has one.
  const float product_alpha = alpha ? cf.a * ct.a : cf.a;
  switch (function) {
    case TextureFunction::kReplace:
      return {color ? t : f, alpha ? ct.a : cf.a};
    case TextureFunction::kModulate:
      return {color ? f * t : f, product_alpha};
    case TextureFunction::kDecal:
      if (format == TextureFormat::kRgb8) return {t, cf.a};
      if (format != TextureFormat::kRgba8 && format != TextureFormat::kRgba32f) return cf;
      return {glm::mix(f, t, ct.a), cf.a};
    case TextureFunction::kBlend:
      return {color ? f * (1.0f - t) + glm::vec3(cc) * t : f,
              intensity ? cf.a * (1.0f - ct.a) + cc.a * ct.a : product_alpha};
    case TextureFunction::kAdd:
      return {color ? glm::min(f + t, glm::vec3(1)) : f,
              intensity ? std::min(cf.a + ct.a, 1.0f) : product_alpha};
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
