// Scenes for the hidden-surface methods (hsr_scene.hpp).
#include "facet/scene/hsr_scene.hpp"

#include <glm/geometric.hpp>

#include "facet/geom/normals.hpp"
#include "facet/hsr/screen_scene.hpp"
#include "facet/shading/light.hpp"
#include "facet/shading/lighting.hpp"
#include "facet/xform/normal_matrix.hpp"

namespace facet::scene {

hsr::HsrScene hsr_scene(const Scene& scene) {
  hsr::HsrScene out{scene.width, scene.height, glm::dvec4(scene.background), {}};
  const std::vector<SceneLight> defaults = default_lights();
  const std::vector<SceneLight>& scene_lights = scene.lights.empty() ? defaults : scene.lights;
  std::vector<shading::Light> lights;
  for (const SceneLight& l : scene_lights)
    lights.push_back(l.in_eye_space ? l.light : shading::to_eye(l.light, scene.camera.view));
  for (const Object& object : scene.objects) {
    const glm::mat4 modelview = scene.camera.view * object.model;
    const glm::dmat4 mvp = glm::dmat4(scene.camera.projection * modelview);
    const geom::Mesh& mesh = *object.mesh;
    std::vector<glm::dvec4> colors;
    if (object.shading == Shading::kUnlit) {
      for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        colors.push_back(
            glm::dvec4((mesh.colors.empty() ? glm::vec4(1) : mesh.colors[i]) * object.color));
      hsr::add_mesh(out, mesh, mvp, colors);
      continue;
    }
    const glm::mat3 normal_matrix = xform::normal_matrix(modelview);
    const auto light = [&](glm::vec3 p, glm::vec3 n) {
      const glm::vec3 pe = glm::vec3(modelview * glm::vec4(p, 1));
      const glm::vec3 ne = glm::normalize(normal_matrix * n);
      return glm::dvec4(shading::illuminate(scene.lighting, lights, object.material, pe, ne));
    };
    if (object.shading == Shading::kFlat) {
      // Each face its own three vertices and one colour.
      geom::Mesh faces;
      for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[t]],
                        b = mesh.positions[mesh.indices[t + 1]],
                        c = mesh.positions[mesh.indices[t + 2]];
        const glm::vec3 n = geom::face_normal(a, b, c);
        const glm::dvec4 color =
            glm::length(n) > 0 ? light((a + b + c) / 3.0f, n) : glm::dvec4(0, 0, 0, 1);
        for (const glm::vec3& p : {a, b, c}) {
          faces.indices.push_back(static_cast<std::uint32_t>(faces.positions.size()));
          faces.positions.push_back(p);
          colors.push_back(color);
        }
      }
      hsr::add_mesh(out, faces, mvp, colors);
      continue;
    }
    const geom::Mesh smooth = mesh.normals.empty() ? geom::with_vertex_normals(mesh) : mesh;
    for (std::size_t i = 0; i < smooth.positions.size(); ++i)
      colors.push_back(light(smooth.positions[i], smooth.normals[i]));
    hsr::add_mesh(out, smooth, mvp, colors);
  }
  return out;
}

}  // namespace facet::scene
