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
#include <span>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/pipeline/texture.hpp"

namespace facet::pipeline {

enum class TextureFunction : std::uint8_t { kModulate, kDecal, kBlend, kReplace, kAdd };

glm::vec4 apply_texture_function(TextureFunction function, TextureFormat format, glm::vec4 cf,
                                 glm::vec4 ct, glm::vec4 env_color = {0, 0, 0, 0}) noexcept;

}  // namespace facet::pipeline
