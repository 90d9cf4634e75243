// Light constructors and the eye-space fix.
#include "facet/shading/light.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace facet::shading {

Light Light::from_direction(glm::vec3 towards_light, glm::vec3 color) {
  Light l;
  l.position = glm::vec4(glm::normalize(towards_light), 0);
  l.diffuse = l.specular = color;
  return l;
}

Light Light::at_point(glm::vec3 p, glm::vec3 color) {
  Light l;
  l.position = glm::vec4(p, 1);
  l.diffuse = l.specular = color;
  return l;
}

Light to_eye(const Light& light, const glm::mat4& modelview) noexcept {
  Light eye = light;
  eye.position = modelview * light.position;
  eye.spot_direction = glm::mat3(modelview) * light.spot_direction;
  return eye;
}

}  // namespace facet::shading
