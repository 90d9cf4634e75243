// A lit test scene shared by the shading tests: a sphere on a floor seen from above and in
// front, the uniforms that light it, the same scene as Mesa's reference renderers take it, and
// the share of covered pixels on which two images agree.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/geom/builtin_meshes.hpp"
#include "facet/shading/lit_shaders.hpp"
#include "facet/xform/normal_matrix.hpp"
#include "reference/osmesa_reference.hpp"

namespace facet::testing {

using shading::Light;
using shading::LightingModel;
using shading::LitUniforms;
using shading::Material;

inline constexpr int kSize = 192;

// A sphere standing on a square floor.
inline geom::Mesh sphere_and_floor() {
  geom::Mesh m = geom::uv_sphere(40, 20);
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (glm::vec3 p :
       {glm::vec3(-3, -3, -1), glm::vec3(3, -3, -1), glm::vec3(3, 3, -1), glm::vec3(-3, 3, -1)}) {
    m.positions.push_back(p);
    m.normals.push_back({0, 0, 1});
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  return m;
}

struct Case {
  std::vector<Light> lights;  // in world coordinates
  Material material;
  LightingModel model;
};

inline LitUniforms uniforms_for(const Case& c) {
  LitUniforms u;
  u.projection = glm::perspective(glm::radians(40.0f), 1.0f, 1.0f, 20.0f);
  u.modelview = glm::lookAt(glm::vec3(0, -6.5f, 3.5f), glm::vec3(0, 0, -0.3f), glm::vec3(0, 0, 1));
  u.normal_matrix = xform::normal_matrix(u.modelview);
  u.model = c.model;
  for (const Light& l : c.lights) u.lights.push_back(to_eye(l, u.modelview));
  u.front = u.back = c.material;
  return u;
}

// The mesh under the uniforms, as Mesa's reference renderers take it (spans into mesh and u).
inline reference::OsmesaLitScene mesa_scene(const geom::Mesh& mesh, const LitUniforms& u,
                                            bool flat) {
  reference::OsmesaLitScene scene;
  scene.positions = mesh.positions;
  scene.normals = mesh.normals;
  scene.indices = mesh.indices;
  scene.projection = u.projection;
  scene.modelview = u.modelview;
  scene.lights = u.lights;
  scene.material = u.front;
  scene.model = u.model;
  scene.flat = flat;
  scene.fog = u.fog;
  return scene;
}

// The share of covered pixels (not black in either image) whose channels differ by at most
// `tolerance`.
inline double agreement(const ImageRgba8& a, const ImageRgba8& b, int tolerance, int* covered_out) {
  int covered = 0, close = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    const Rgba8 p = a.pixels()[i], q = b.pixels()[i];
    const Rgba8 black{0, 0, 0, 255};
    if (p == black && q == black) continue;
    ++covered;
    const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
    close += d <= tolerance;
  }
  *covered_out = covered;
  return covered ? double(close) / covered : 0;
}

// Three lightings: a directional light on matte red, an attenuated point light on shiny blue
// with a local viewer, and a spot light with a green fill on a material with emission.
inline std::vector<Case> cases() {
  std::vector<Case> out;
  {  // White directional light, a matte red material with a soft highlight.
    Case c;
    Light sun = Light::from_direction({0.4f, -0.5f, 0.8f});
    sun.ambient = glm::vec3(0.1f);
    c.lights = {sun};
    c.material.ambient = {0.3f, 0.05f, 0.05f};
    c.material.diffuse = {0.8f, 0.15f, 0.1f};
    c.material.specular = glm::vec3(0.5f);
    c.material.shininess = 20;
    out.push_back(c);
  }
  {  // A point light with linear and quadratic attenuation, a shiny blue, local viewer.
    Case c;
    Light lamp = Light::at_point({-1.5f, -2, 2}, {1, 0.95f, 0.8f});
    lamp.constant_attenuation = 0.5f;
    lamp.linear_attenuation = 0.1f;
    lamp.quadratic_attenuation = 0.05f;
    c.lights = {lamp};
    c.material.diffuse = {0.2f, 0.3f, 0.9f};
    c.material.specular = glm::vec3(0.9f);
    c.material.shininess = 60;
    c.model.local_viewer = true;
    out.push_back(c);
  }
  {  // A spot light from above and a dim green fill light, a material with emission.
    Case c;
    Light spot = Light::at_point({0.5f, -1, 4}, {1, 1, 1});
    spot.spot_direction = {-0.1f, 0.2f, -1};
    spot.spot_cutoff = 25;
    spot.spot_exponent = 8;
    Light fill = Light::from_direction({-1, 0.3f, 0.2f}, {0.1f, 0.4f, 0.1f});
    c.lights = {spot, fill};
    c.material.diffuse = {0.7f, 0.7f, 0.6f};
    c.material.specular = {0.3f, 0.3f, 0.3f};
    c.material.emission = {0.05f, 0.02f, 0};
    c.material.shininess = 10;
    c.model.global_ambient = glm::vec3(0.1f);
    out.push_back(c);
  }
  return out;
}

}  // namespace facet::testing
