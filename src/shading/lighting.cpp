// The lighting equation (lighting.hpp).
#include "facet/shading/lighting.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace facet::shading {

glm::vec3 light_contribution(const LightingModel& model, const Light& light,
                             const Material& material, glm::vec3 position,
                             glm::vec3 normal) noexcept {
  glm::vec3 l;
  float attenuation = 1;
  if (light.directional()) {
    l = glm::normalize(glm::vec3(light.position));
  } else {
    // A point light at a homogeneous position (w ≠ 0 after a projective model-view).
    const glm::vec3 to_light = glm::vec3(light.position) / light.position.w - position;
    const float d = glm::length(to_light);
    l = d > 0 ? to_light / d : normal;
    attenuation = 1.0f / (light.constant_attenuation + light.linear_attenuation * d +
                          light.quadratic_attenuation * d * d);
  }
  if (light.spot()) {
    const float cos_angle = glm::dot(-l, glm::normalize(light.spot_direction));
    if (cos_angle < std::cos(glm::radians(light.spot_cutoff))) return glm::vec3(0);
    attenuation *= std::pow(std::max(cos_angle, 0.0f), light.spot_exponent);
  }
  const float l_dot_n = glm::dot(l, normal);
  glm::vec3 color = material.ambient * light.ambient;
  if (l_dot_n > 0) {
    color += material.diffuse * light.diffuse * l_dot_n;
    const glm::vec3 v = model.local_viewer ? glm::normalize(-position) : glm::vec3(0, 0, 1);
    float cosine;
    if (model.reflection == ReflectionModel::kPhong) {
      const glm::vec3 r = 2 * l_dot_n * normal - l;
      cosine = glm::dot(v, r);
    } else {
      const glm::vec3 h = l + v;
      const float length = glm::length(h);
      cosine = length > 0 ? glm::dot(normal, h / length) : 0;
    }
    // max(cos, 0)^α, with 0⁰ = 1 as in GL: a shininess of 0 makes the whole lit side specular.
    color +=
        material.specular * light.specular * std::pow(std::max(cosine, 0.0f), material.shininess);
  }
  return attenuation * color;
}

glm::vec4 illuminate(const LightingModel& model, std::span<const Light> lights,
                     const Material& material, glm::vec3 position, glm::vec3 normal) noexcept {
  glm::vec3 color = material.emission + material.ambient * model.global_ambient;
  for (const Light& light : lights)
    color += light_contribution(model, light, material, position, normal);
  return glm::vec4(glm::clamp(color, 0.0f, 1.0f), glm::clamp(material.alpha, 0.0f, 1.0f));
}

}  // namespace facet::shading
