// The lighting equation (lighting.hpp).
#include "facet/shading/lighting.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace facet::shading {

SurfaceLighting prepare_lighting(const LightingModel& model, std::span<const Light> lights,
                                 const Material& material) {
  SurfaceLighting s;
  s.base = material.emission + material.ambient * model.global_ambient;
  s.alpha = std::clamp(material.alpha, 0.0f, 1.0f);
  s.shininess = material.shininess;
  s.local_viewer = model.local_viewer;
  s.reflection = model.reflection;
  for (const Light& light : lights) {
    LightTerms t;
    t.directional = light.directional();
    // A point light at a homogeneous position (w ≠ 1 after a projective model-view).
    t.position = t.directional ? glm::normalize(glm::vec3(light.position))
                               : glm::vec3(light.position) / light.position.w;
    t.ambient = material.ambient * light.ambient;
    t.diffuse = material.diffuse * light.diffuse;
    t.specular = material.specular * light.specular;
    t.constant = light.constant_attenuation;
    t.linear = light.linear_attenuation;
    t.quadratic = light.quadratic_attenuation;
    t.attenuated = !t.directional && (t.constant != 1 || t.linear != 0 || t.quadratic != 0);
    t.spot = light.spot();
    if (t.spot) {
      t.spot_direction = glm::normalize(light.spot_direction);
      t.spot_cos_cutoff = std::cos(glm::radians(light.spot_cutoff));
      t.spot_exponent = light.spot_exponent;
    }
    s.lights.push_back(t);
  }
  return s;
}

namespace {

simd::Vec3<float> lanes(glm::vec3 v) {
  return {v.x, v.y, v.z};
}

}  // namespace

glm::vec3 light_contribution(const LightingModel& model, const Light& light,
                             const Material& material, glm::vec3 position, glm::vec3 normal) {
  SurfaceLighting s = prepare_lighting(model, std::span(&light, 1), material);
  s.base = glm::vec3(0);
  const simd::Vec3<float> c = light_sum(s, lanes(position), lanes(normal));
  return {c.x, c.y, c.z};
}

glm::vec4 illuminate(const LightingModel& model, std::span<const Light> lights,
                     const Material& material, glm::vec3 position, glm::vec3 normal) {
  const SurfaceLighting s = prepare_lighting(model, lights, material);
  const simd::Vec3<float> c = lit_color(s, lanes(position), lanes(normal));
  return {c.x, c.y, c.z, s.alpha};
}

}  // namespace facet::shading
