// Projective texturing: a slide projector. A positional light throws a picture (the slide) into
// the scene: each lit point p is carried by the projector's view V and perspective projection P
// into texture coordinates
//
//   (s, t, r, q) = B·P·V·p        B: x and y from [−1, 1] to [0, 1] (scale ½, translate ½)
//
// — GL's EYE_LINEAR texture-coordinate generation with the texture matrix B·P·V — and the texel at
// (s/q, t/q), divided per fragment, colours that light at p. Points behind the projector (q ≤ 0)
// get none of its light; beside the slide the sampler's wrap mode decides (the default, a black
// border, confines the light to the projector's frustum).
#pragma once

#include <memory>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"

namespace facet::shading {

struct Projector {
  std::shared_ptr<const pipeline::Texture> slide;
  pipeline::Sampler sampler;
  glm::mat4 world_to_slide{1};  // B·P·V
};

// B·P·V for a projector at `position` aimed at `at` with `up` above, its frustum `fovy_degrees`
// high and `aspect` (width / height) wide. Throws kInvalidArgument for a field of view outside
// (0, 180), an aspect ≤ 0, `at` at the position or `up` along the direction.
glm::mat4 projector_matrix(glm::vec3 position, glm::vec3 at, glm::vec3 up, float fovy_degrees,
                           float aspect);

// The slide's colour at a point whose coordinates are strq = B·P·V·p, changing by ddx and ddy
// per pixel (for the level of detail): black where q ≤ 0.
glm::vec3 projected_color(const Projector& projector, glm::vec4 strq, glm::vec4 ddx,
                          glm::vec4 ddy) noexcept;

}  // namespace facet::shading
