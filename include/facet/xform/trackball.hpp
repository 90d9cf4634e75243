// The virtual trackball: a mouse drag from one window position to another becomes a rotation of
// the unit sphere under the cursor (Angel's trackball).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "facet/xform/quaternion.hpp"

namespace facet::xform {

// Normalized coordinates in [−1, 1]² (y up) of a window pixel (x, y), with y measured from the top
// as window systems report it.
glm::dvec2 window_to_trackball(double x, double y, int width, int height);

// The point of the trackball sphere under p: (x, y, √(1 − x² − y²)) inside the unit disc; outside
// it, the nearest point of the sphere's rim (z = 0).
glm::dvec3 trackball_point(glm::dvec2 p) noexcept;

// The rotation taking the sphere point under `from` to the one under `to`: about p1 × p2, by the
// angle between them. Identical points give the identity.
Quaternion trackball_rotation(glm::dvec2 from, glm::dvec2 to);

}  // namespace facet::xform
