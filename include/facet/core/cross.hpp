// The 2D cross product (the perp-dot product): the z of the 3D cross product of two vectors in
// the plane, a·b⊥ = |a||b| sin θ. Positive where b turns counter-clockwise from a, zero where
// they are parallel; the orientation test of clippers, fills and strokes.
#pragma once

#include <glm/vec2.hpp>

namespace facet {

inline double cross(glm::dvec2 a, glm::dvec2 b) noexcept {
  return a.x * b.y - a.y * b.x;
}

}  // namespace facet
