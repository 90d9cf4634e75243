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

namespace {

glm::vec4 source_of(const CombineArgument& a, const CombineInputs& in) noexcept {
  switch (a.source) {
    case CombineSourceKind::kTexture:
      return in.texels[static_cast<std::size_t>(in.unit)];
    case CombineSourceKind::kTextureUnit:
      return in.texels[static_cast<std::size_t>(a.unit)];
    case CombineSourceKind::kConstant:
      return in.constant;
    case CombineSourceKind::kPrimary:
      return in.primary;
    case CombineSourceKind::kPrevious:
      break;
  }
  return in.previous;
}

// An argument's colour (its operand applied) for the RGB function.
glm::vec3 rgb_argument(const CombineArgument& a, const CombineInputs& in) noexcept {
  const glm::vec4 s = source_of(a, in);
  switch (a.operand) {
    case CombineOperand::kColor:
      return glm::vec3(s);
    case CombineOperand::kOneMinusColor:
      return glm::vec3(1) - glm::vec3(s);
    case CombineOperand::kAlpha:
      return glm::vec3(s.a);
    case CombineOperand::kOneMinusAlpha:
      break;
  }
  return glm::vec3(1 - s.a);
}

// An argument's alpha for the alpha function (its operand's alpha forms).
float alpha_argument(const CombineArgument& a, const CombineInputs& in) noexcept {
  const float s = source_of(a, in).a;
  return a.operand == CombineOperand::kOneMinusAlpha || a.operand == CombineOperand::kOneMinusColor
             ? 1 - s
             : s;
}

template <typename T>
T apply_combine(CombineFunction f, const T& a0, const T& a1, const T& a2) noexcept {
  switch (f) {
    case CombineFunction::kReplace:
      return a0;
    case CombineFunction::kModulate:
      return a0 * a1;
    case CombineFunction::kAdd:
      return a0 + a1;
    case CombineFunction::kAddSigned:
      return a0 + a1 - T(0.5f);
    case CombineFunction::kInterpolate:
      return a0 * a2 + a1 * (T(1) - a2);
    case CombineFunction::kSubtract:
      return a0 - a1;
    default:
      return a0;
  }
}

}  // namespace

glm::vec4 combine(const TextureCombine& c, const CombineInputs& in) noexcept {
  const glm::vec3 r0 = rgb_argument(c.rgb_args[0], in), r1 = rgb_argument(c.rgb_args[1], in);
  glm::vec3 rgb;
  float alpha;
  if (c.rgb == CombineFunction::kDot3Rgb || c.rgb == CombineFunction::kDot3Rgba) {
    const glm::vec3 d = (r0 - 0.5f) * (r1 - 0.5f);
    const float dot = 4 * (d.x + d.y + d.z);
    rgb = glm::vec3(dot);
    if (c.rgb == CombineFunction::kDot3Rgba)
      return glm::clamp(glm::vec4(dot * c.rgb_scale), 0.0f, 1.0f);
  } else {
    rgb = apply_combine(c.rgb, r0, r1, rgb_argument(c.rgb_args[2], in));
  }
  alpha = apply_combine(c.alpha, alpha_argument(c.alpha_args[0], in),
                        alpha_argument(c.alpha_args[1], in), alpha_argument(c.alpha_args[2], in));
  return glm::clamp(glm::vec4(rgb * c.rgb_scale, alpha * c.alpha_scale), 0.0f, 1.0f);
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
  const glm::vec4 t = unit.texture->target() == TextureTarget::kCubeMap
                          ? texture_cube(*unit.texture, unit.sampler, glm::vec3(strq),
                                         glm::vec3(ddx), glm::vec3(ddy))
                          : texture_grad(*unit.texture, unit.sampler, p, dx, dy);
  if (!unit.depth_as) return t;
  switch (*unit.depth_as) {
    case TextureFormat::kA8:
      return {0, 0, 0, t.r};
    case TextureFormat::kI8:
      return glm::vec4(t.r);
    default:
      return {t.r, t.r, t.r, 1};
  }
}

}  // namespace facet::pipeline
