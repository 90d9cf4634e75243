// The fog factor (fog.hpp).
#include "facet/shading/fog.hpp"

#include <algorithm>
#include <cmath>

namespace facet::shading {

float fog_factor(const Fog& fog, float z) noexcept {
  float f = 1;
  switch (fog.mode) {
    case FogMode::kLinear:
      f = (fog.end - z) / (fog.end - fog.start);
      break;
    case FogMode::kExponential:
      f = std::exp(-fog.density * z);
      break;
    case FogMode::kExponentialSquared: {
      const float dz = fog.density * z;
      f = std::exp(-dz * dz);
      break;
    }
  }
  return std::clamp(f, 0.0f, 1.0f);
}

std::optional<FogMode> parse_fog_mode(std::string_view name) {
  if (name == "linear") return FogMode::kLinear;
  if (name == "exp") return FogMode::kExponential;
  if (name == "exp2") return FogMode::kExponentialSquared;
  return std::nullopt;
}

}  // namespace facet::shading
