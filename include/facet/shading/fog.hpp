// Fog (depth cueing): a fragment's colour blended towards the fog colour with its distance from
// the eye,
//
//   C = f·Cs + (1 − f)·Cf,   f clamped to [0, 1], f = 1 meaning no fog,
//
// with the fog factor f of OpenGL's three modes at the eye distance z:
//
//   linear:                     f = (end − z) / (end − start)
//   exponential:                f = e^(−density·z)
//   exponential squared:        f = e^(−(density·z)²)   (the texts' "Gaussian" fog)
//
// As GL (GL_FRAGMENT_DEPTH), z is the eye-space depth |z_eye|, interpolated across a primitive
// and turned into f per fragment. Alpha is left as it is.
#pragma once

#include <optional>
#include <string_view>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::shading {

enum class FogMode { kLinear, kExponential, kExponentialSquared };

struct Fog {
  FogMode mode = FogMode::kExponential;  // GL's default
  glm::vec3 color{0};
  float density = 1;         // exponential modes, ≥ 0
  float start = 0, end = 1;  // linear mode, start ≠ end
};

// f at eye depth `z` (≥ 0), clamped to [0, 1].
float fog_factor(const Fog& fog, float z) noexcept;

// The colour fogged at eye depth `z`.
inline glm::vec4 apply_fog(const Fog& fog, glm::vec4 color, float z) noexcept {
  const float f = fog_factor(fog, z);
  return {f * glm::vec3(color) + (1 - f) * fog.color, color.a};
}

// "linear", "exp" or "exp2".
std::optional<FogMode> parse_fog_mode(std::string_view name);

}  // namespace facet::shading
