// The fixed-function texture environment (GL 1.x glTexEnv): how a texture unit combines the
// fragment's colour Cf with its texel Ct. Units apply in order, each taking the previous one's
// result (multitexturing). The result depends on the texture's base format (GL 1.5 tables 3.22
// and 3.23): a luminance texel Lt has no colour of its own and an RGB one no alpha, so those
// pass the fragment's through.
//
//   function  RGB                          RGBA                               alpha (L, LA, RGB,
//   RGBA) REPLACE   Ct                           Ct                                 Af, At, Af, At
//   MODULATE  Cf·Ct                        Cf·Ct                              Af, Af·At, Af, Af·At
//   DECAL     Ct                           Cf(1 − At) + Ct·At                 (RGB, RGBA only) Af
//   BLEND     Cf(1 − Ct) + Cc·Ct           the same                           Af, Af·At, Af, Af·At
//   ADD       Cf + Ct (clamped)            the same                           Af, Af·At, Af, Af·At
//
// Cc is the unit's environment colour. DECAL is undefined for L and LA; Facet passes Cf through.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"

namespace facet::pipeline {

enum class TextureFunction : std::uint8_t { kModulate, kDecal, kBlend, kReplace, kAdd };

// "modulate", "decal", "blend", "replace" or "add"; nullopt for anything else.
std::optional<TextureFunction> parse_texture_function(std::string_view name);

glm::vec4 apply_texture_function(TextureFunction function, TextureFormat format, glm::vec4 cf,
                                 glm::vec4 ct, glm::vec4 env_color = {0, 0, 0, 0}) noexcept;

// One fixed-function texture unit: a texture, how it is sampled and how it combines.
struct TextureUnit {
  const Texture* texture = nullptr;
  Sampler sampler;
  TextureFunction function = TextureFunction::kModulate;
  glm::vec4 env_color{0, 0, 0, 0};
};

// The unit's texel for interpolated coordinates (s, t, r, q) changing by ddx and ddy per pixel:
// the projective division (s/q, t/q, r/q), whose derivatives are taken across the fragment's
// 2×2 quad as a GPU takes them, then a lookup in the texture (cube maps by direction).
glm::vec4 unit_texel(const TextureUnit& unit, glm::vec4 strq, glm::vec4 ddx,
                     glm::vec4 ddy) noexcept;

// The fragment colour after the unit: its function applied to cf and its texel.
inline glm::vec4 apply_texture_unit(const TextureUnit& unit, glm::vec4 cf, glm::vec4 strq,
                                    glm::vec4 ddx, glm::vec4 ddy) noexcept {
  return apply_texture_function(unit.function, unit.texture->format(), cf,
                                unit_texel(unit, strq, ddx, ddy), unit.env_color);
}

}  // namespace facet::pipeline
