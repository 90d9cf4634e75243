// Projected (planar) shadows: the matrix that flattens geometry onto a plane along the rays from
// a light, for drawing an object's shadow as a second, dark copy of it.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace facet::xform {

// plane = (a, b, c, d) for a·x + b·y + c·z + d = 0; light = (x, y, z, 1) for a point light or
// (x, y, z, 0) for a directional one. M = (plane·light)·I − light·planeᵀ maps every point p to
// where the line from the light through p meets the plane. Throws when the light lies on the
// plane (or shines parallel to it).
glm::dmat4 projected_shadow(glm::dvec4 plane, glm::dvec4 light);

}  // namespace facet::xform
