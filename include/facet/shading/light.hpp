// Light sources as OpenGL's fixed-function pipeline has them: a homogeneous position (w = 0: a
// directional light shining from that direction; w = 1: a point light), ambient, diffuse and
// specular colours, attenuation 1 / (a + b·d + c·d²) for point lights, and an optional spot
// (direction, cutoff angle, cos^exponent falloff).
//
// A light's position and spot direction are given in object coordinates and fixed in eye
// coordinates by the model-view matrix current when they are set (glLightfv's rule), which is
// what makes the texts' four "moving light" cases work: set the light under the camera alone
// (it moves with the eye), under the camera and the scene's transform (fixed in the world),
// under an object's transform (it moves with the object), or under its own transform.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::shading {

struct Light {
  glm::vec4 position{0, 0, 1, 0};  // GL's default: directional, shining down −z
  glm::vec3 ambient{0};
  glm::vec3 diffuse{1};
  glm::vec3 specular{1};
  float constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
  glm::vec3 spot_direction{0, 0, -1};
  float spot_cutoff = 180;  // degrees: 0 to 90 makes a spot; 180 shines every way
  float spot_exponent = 0;  // 0 to 128

  bool directional() const noexcept { return position.w == 0; }
  bool spot() const noexcept { return spot_cutoff != 180; }

  // A white directional light shining from `towards_light` (towards the light, not from it).
  static Light from_direction(glm::vec3 towards_light, glm::vec3 color = glm::vec3(1));
  // A white point light at `p`.
  static Light at_point(glm::vec3 p, glm::vec3 color = glm::vec3(1));
};

// The light fixed in eye coordinates by `modelview`: the position transformed by it, the spot
// direction by its upper 3×3 part.
Light to_eye(const Light& light, const glm::mat4& modelview) noexcept;

}  // namespace facet::shading
