// Surface materials: the reflection coefficients of the lighting equation, per colour component
// (ambient, diffuse, specular), the emission, the specular exponent and the alpha. The defaults
// are OpenGL's.
#pragma once

#include <glm/vec3.hpp>

namespace facet::shading {

struct Material {
  glm::vec3 ambient{0.2f};
  glm::vec3 diffuse{0.8f};
  glm::vec3 specular{0};
  glm::vec3 emission{0};
  float shininess = 0;  // the exponent α (Phong) or β (Blinn–Phong), 0 to 128 in GL
  float alpha = 1;      // the lit colour's alpha (GL takes the diffuse alpha)
};

}  // namespace facet::shading
