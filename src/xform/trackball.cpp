// Mapping mouse positions onto the trackball sphere and drags into rotations.
#include "facet/xform/trackball.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::xform {

glm::dvec2 window_to_trackball(double x, double y, int width, int height) {
  if (width < 1 || height < 1) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("trackball: window size ", width, "x", height, " must be positive"));
  }
  return {(2 * x - width) / width, (height - 2 * y) / height};
}

glm::dvec3 trackball_point(glm::dvec2 p) noexcept {
  const double d2 = glm::dot(p, p);
  if (d2 <= 1) return {p.x, p.y, std::sqrt(1 - d2)};
  const glm::dvec2 rim = p / std::sqrt(d2);
  return {rim.x, rim.y, 0};
}

Quaternion trackball_rotation(glm::dvec2 from, glm::dvec2 to) {
  const glm::dvec3 p1 = trackball_point(from), p2 = trackball_point(to);
  const glm::dvec3 axis = glm::cross(p1, p2);
  const double sin_angle = glm::length(axis);
  if (sin_angle < 1e-12) return {};
  const double angle = std::atan2(sin_angle, std::clamp(glm::dot(p1, p2), -1.0, 1.0));
  return from_axis_angle(axis, angle);
}

}  // namespace facet::xform
