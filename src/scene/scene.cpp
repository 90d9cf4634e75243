// The default scene and the camera that frames a model.
#include "facet/scene/scene.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/geom/builtin_meshes.hpp"
#include "facet/proc/sierpinski_gasket.hpp"

namespace facet::scene {

Scene default_scene(int width, int height) {
  Scene s;
  s.width = width;
  s.height = height;
  s.background = {0.16f, 0.17f, 0.2f, 1};
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  s.camera.view = glm::lookAt(glm::vec3(0, 0.4f, 3.2f), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  s.camera.projection = glm::perspective(glm::radians(40.0f), aspect, 0.1f, 20.0f);
  Object cube;
  cube.mesh = std::make_shared<const geom::Mesh>(geom::color_cube());
  cube.model = glm::translate(glm::mat4(1), glm::vec3(-0.85f, 0, 0)) *
               glm::rotate(glm::mat4(1), glm::radians(30.0f), glm::vec3(1, 0, 0)) *
               glm::rotate(glm::mat4(1), glm::radians(-35.0f), glm::vec3(0, 1, 0));
  s.objects.push_back(cube);
  Object gasket;
  gasket.mesh = std::make_shared<const geom::Mesh>(proc::sierpinski_gasket(4));
  gasket.model = glm::translate(glm::mat4(1), glm::vec3(0.9f, -0.05f, 0)) *
                 glm::rotate(glm::mat4(1), glm::radians(-20.0f), glm::vec3(1, 0, 0)) *
                 glm::rotate(glm::mat4(1), glm::radians(25.0f), glm::vec3(0, 1, 0)) *
                 glm::scale(glm::mat4(1), glm::vec3(0.75f));
  s.objects.push_back(gasket);
  return s;
}

Scene scene_for_mesh(std::shared_ptr<const geom::Mesh> mesh, int width, int height) {
  Scene s;
  s.width = width;
  s.height = height;
  s.background = {0.16f, 0.17f, 0.2f, 1};
  const geom::Bounds3 b = mesh->bounds();
  const glm::vec3 centre = 0.5f * (b.min + b.max);
  const float radius = std::max(0.5f * glm::length(b.max - b.min), 1e-6f);
  const float fovy = glm::radians(40.0f);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  // The bounding sphere fits the narrower of the two fields of view.
  const float half = std::min(fovy, 2 * std::atan(std::tan(fovy / 2) * aspect)) / 2;
  const float distance = radius / std::sin(half) * 1.05f;
  const glm::vec3 direction = glm::normalize(glm::vec3(0, 0.35f, 1));
  s.camera.view = glm::lookAt(centre + direction * distance, centre, glm::vec3(0, 1, 0));
  s.camera.projection = glm::perspective(fovy, aspect, distance * 0.01f, distance + 2 * radius);
  Object o;
  o.mesh = std::move(mesh);
  o.shading = Shading::kGouraud;
  s.objects.push_back(o);
  return s;
}

bool Object::translucent() const noexcept {
  if (shading != Shading::kUnlit) return material.alpha < 1;
  if (color.a < 1) return true;
  return mesh && std::any_of(mesh->colors.begin(), mesh->colors.end(),
                             [](const glm::vec4& c) { return c.a < 1; });
}

std::vector<SceneLight> default_lights() {
  shading::Light key = shading::Light::from_direction({-0.5f, 0.6f, 0.8f}, glm::vec3(0.85f));
  shading::Light fill = shading::Light::from_direction({0.8f, 0.1f, 0.5f}, glm::vec3(0.3f));
  fill.specular = glm::vec3(0);
  shading::Light rim = shading::Light::from_direction({0.2f, 0.5f, -1}, glm::vec3(0.25f));
  rim.specular = glm::vec3(0);
  return {{key, true}, {fill, true}, {rim, true}};
}

}  // namespace facet::scene
