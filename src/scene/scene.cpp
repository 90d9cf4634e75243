// The default scene and the camera that frames a model.
#include "facet/scene/scene.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/geom/builtin_meshes.hpp"
#include "facet/geom/teapot.hpp"
#include "facet/xform/shadow.hpp"

namespace facet::scene {

Scene default_scene(int width, int height, int teapot_divisions) {
  Scene s;
  s.width = width;
  s.height = height;
  s.background = {0.1f, 0.11f, 0.13f, 1};
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  s.camera.view =
      glm::lookAt(glm::vec3(2.8f, 3.9f, 7.2f), glm::vec3(0.15f, 1.25f, 0), glm::vec3(0, 1, 0));
  s.camera.projection = glm::perspective(glm::radians(36.0f), aspect, 0.5f, 60.0f);
  // A warm key light from the upper left, a cool fill from the right, a rim light from behind,
  // fixed in the world.
  shading::Light key =
      shading::Light::from_direction({-0.6f, 1.5f, 0.8f}, glm::vec3(0.85f, 0.8f, 0.72f));
  shading::Light fill =
      shading::Light::from_direction({1.0f, 0.35f, 0.4f}, glm::vec3(0.22f, 0.26f, 0.34f));
  fill.specular = glm::vec3(0.1f);
  shading::Light rim = shading::Light::from_direction({0.3f, 0.6f, -1.0f}, glm::vec3(0.35f));
  s.lights = {{key, false}, {fill, false}, {rim, false}};
  s.lighting.global_ambient = glm::vec3(0.12f);
  s.lighting.local_viewer = true;
  // The ground fades into the background towards the horizon.
  s.fog = shading::Fog{shading::FogMode::kLinear, glm::vec3(s.background), 1, 10, 34};
  Object teapot;
  teapot.mesh = std::make_shared<const geom::Mesh>(geom::teapot_mesh(teapot_divisions));
  teapot.shading = Shading::kPhong;
  teapot.material.ambient = {0.75f, 0.3f, 0.18f};
  teapot.material.diffuse = {0.75f, 0.3f, 0.18f};
  teapot.material.specular = glm::vec3(0.65f);
  teapot.material.shininess = 70;
  s.objects.push_back(teapot);
  // The key light's shadow: the teapot flattened onto the ground along the light's direction
  // (xform::projected_shadow), a hair above it, in the ground's unlit colour.
  Object shadow = teapot;
  shadow.shading = Shading::kUnlit;
  shadow.keep_shading = true;
  shadow.color = {0.19f, 0.2f, 0.23f, 1};
  shadow.model = glm::mat4(xform::projected_shadow({0, 1, 0, -0.004}, glm::dvec4(key.position)));
  s.objects.push_back(shadow);
  Object ground;
  auto plane = std::make_shared<geom::Mesh>();
  for (glm::vec3 p : {glm::vec3(-40, 0, -40), glm::vec3(40, 0, -40), glm::vec3(40, 0, 40),
                      glm::vec3(-40, 0, 40)}) {
    plane->positions.push_back(p);
    plane->normals.push_back({0, 1, 0});
  }
  plane->indices = {0, 2, 1, 0, 3, 2};
  ground.mesh = plane;
  ground.shading = Shading::kPhong;
  ground.material.ambient = ground.material.diffuse = {0.42f, 0.44f, 0.48f};
  ground.material.specular = glm::vec3(0.15f);
  ground.material.shininess = 12;
  s.objects.push_back(ground);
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
  if (std::any_of(textures.begin(), textures.end(), [](const ObjectTexture& t) {
        return t.translucent_texels && t.function != pipeline::TextureFunction::kDecal;
      }))
    return true;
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
