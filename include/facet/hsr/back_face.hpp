// Back-face culling, the two ways the texts give it:
//
//   - in object (or eye) space, a face with outward normal n is visible from the eye e iff
//     (e − p)·n ≥ 0 for a point p of the face (v·n ≥ 0 with v towards the viewer);
//   - after the projection (normalization), the view direction is the z axis, so the test is the
//     sign of the normal's z component: the window-space polygon is counter-clockwise.
//
// For a closed surface, culling alone solves visibility for one convex object; otherwise it
// halves the work of the other methods.
#pragma once

#include <array>

#include <glm/vec3.hpp>

#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

// The counter-clockwise triangle a, b, c (its normal (b − a) × (c − a)) seen from `eye`.
bool front_facing(const std::array<glm::dvec3, 3>& triangle, glm::dvec3 eye) noexcept;

// In window space: counter-clockwise (positive area; zero-area triangles are not front-facing).
bool front_facing(const ScreenTriangle& t) noexcept;

// The scene without its back faces.
HsrScene cull_back_faces(const HsrScene& scene);

}  // namespace facet::hsr
