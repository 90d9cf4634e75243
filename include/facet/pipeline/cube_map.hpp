// Cube-map lookup: a direction's face and face coordinates (the table in GL's specification since
// 1.3), and sampling a cube-map texture with the level of detail from the face coordinates'
// derivatives.
//
// The face is the one of the direction's largest-magnitude component ma; the other two, divided
// by |ma|, lie in [−1, 1] and are remapped to [0, 1] by s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2,
// with sc and tc the components (and signs) GL's table assigns to each face so that a face's
// image reads as seen from the cube's centre. (The texts remap the other two components in their
// x, y, z order, s = (1 + y)/2 and t = (1 + z)/2 on an x face: the same face, but not GL's
// orientation within it.)
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"

namespace facet::pipeline {

struct CubeCoordinates {
  CubeFace face = CubeFace::kPositiveX;
  float sc = 0, tc = 0, ma = 1;  // GL's table: the face's two components and the major one
  glm::vec2 st{0.5f, 0.5f};      // (sc/|ma| + 1)/2, (tc/|ma| + 1)/2
};

// Ties between components go to x, then y (GL leaves them open). The zero vector gives +X at
// its centre.
CubeCoordinates cube_coordinates(glm::vec3 r) noexcept;
// The coordinates of r on a given face (its major component taken as that face's, whatever the
// others are).
CubeCoordinates cube_face_coordinates(CubeFace face, glm::vec3 r) noexcept;

// The derivatives of a face's (s, t) for a direction r changing by dr, on r's face.
glm::vec2 cube_face_derivative(const CubeCoordinates& c, glm::vec3 dr) noexcept;

// GLSL's textureGrad on a samplerCube: the face of r, the level of detail from the derivatives of
// its face coordinates, each face sampled as a 2D texture with the sampler's s and t wraps.
glm::vec4 texture_cube(const Texture& cube, const Sampler& sampler, glm::vec3 r, glm::vec3 ddx,
                       glm::vec3 ddy, float bias = 0) noexcept;
glm::vec4 texture_cube_lod(const Texture& cube, const Sampler& sampler, glm::vec3 r,
                           float lambda) noexcept;

}  // namespace facet::pipeline
