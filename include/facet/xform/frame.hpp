// Frames (an origin and three basis vectors), change of frame, affine and convex combinations,
// and barycentric coordinates.
//
// Points and vectors are told apart by w (1 and 0). A frame's matrix takes coordinates in the
// frame to world coordinates: its columns are the basis vectors and the origin.
#pragma once

#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace facet::xform {

struct Frame {
  glm::dvec3 origin{0, 0, 0};
  glm::dvec3 u{1, 0, 0};
  glm::dvec3 v{0, 1, 0};
  glm::dvec3 w{0, 0, 1};
};

glm::dmat4 frame_to_world(const Frame& frame) noexcept;
// Throws if the basis vectors are linearly dependent.
glm::dmat4 world_to_frame(const Frame& frame);
// Takes coordinates in `from` to coordinates in `to`.
glm::dmat4 change_of_frame(const Frame& from, const Frame& to);

// Σ wᵢ·pᵢ, which is a point only if Σ wᵢ = 1 (checked to 1e-9; throws otherwise, and when the
// spans differ in length or are empty). The convex form also requires every wᵢ ≥ 0.
glm::dvec3 affine_combination(std::span<const glm::dvec3> points, std::span<const double> weights);
glm::dvec3 convex_combination(std::span<const glm::dvec3> points, std::span<const double> weights);

// (α, β, γ) with p = α·a + β·b + γ·c and α + β + γ = 1. The 3D form uses the projection of p onto
// the triangle's plane. Throws for a degenerate (zero-area) triangle.
glm::dvec3 barycentric(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c);
glm::dvec3 barycentric(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c);

}  // namespace facet::xform
