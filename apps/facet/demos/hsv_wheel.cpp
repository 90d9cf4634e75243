// The HSV hexcone's top face as a colour wheel, drawn by converting every sample with
// hsv_to_rgb.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "demos/color_panels.hpp"
#include "facet/core/color_models.hpp"

namespace facet::demos {

std::optional<glm::dvec3> hsv_wheel(glm::dvec2 uv, double) {
  const glm::dvec2 d = (uv - 0.5) * 2.0;  // the unit disc
  const double r = glm::length(d);
  if (r > 1.0) return std::nullopt;
  double hue = std::atan2(d.y, d.x) * 180.0 / std::numbers::pi;
  if (hue < 0) hue += 360.0;
  return hsv_to_rgb({hue, r, 1.0});
}

}  // namespace facet::demos
