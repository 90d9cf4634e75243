// The scene's draw calls.
#include "facet/scene/scene_renderer.hpp"

#include "facet/geom/normals.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/shading/lit_shaders.hpp"
#include "facet/xform/normal_matrix.hpp"

namespace facet::scene {
namespace {

struct MeshVertex {
  glm::vec3 position;
  glm::vec4 color;
};

}  // namespace

ImageRgba8 render_scene(const Scene& scene, const RenderOptions& options) {
  pipeline::Framebuffer fb(scene.width, scene.height, options.samples);
  fb.clear_color(scene.background);
  fb.clear_depth(1);
  pipeline::Renderer renderer(options.threads);
  renderer.state().depth_test = true;
  // The lights in eye coordinates, for every lit object.
  const std::vector<SceneLight> defaults = default_lights();
  const std::vector<SceneLight>& lights = scene.lights.empty() ? defaults : scene.lights;
  shading::LitUniforms lit;
  lit.projection = scene.camera.projection;
  lit.model = scene.lighting;
  lit.two_sided = scene.two_sided;
  for (const SceneLight& l : lights)
    lit.lights.push_back(l.in_eye_space ? l.light : shading::to_eye(l.light, scene.camera.view));
  std::vector<MeshVertex> vertices;
  for (const Object& object : scene.objects) {
    const geom::Mesh& mesh = *object.mesh;
    if (object.shading != Shading::kUnlit) {
      lit.modelview = scene.camera.view * object.model;
      lit.normal_matrix = xform::normal_matrix(lit.modelview);
      lit.front = lit.back = object.material;
      if (object.shading == Shading::kFlat) {
        // One normal per face: every face gets its own vertices.
        geom::Mesh faceted = mesh;
        faceted.normals.clear();
        shading::draw_lit(renderer, fb,
                          geom::with_vertex_normals(faceted, geom::NormalWeighting::kAngle, 0), lit,
                          shading::ShadingMode::kFlat);
      } else {
        shading::draw_lit(renderer, fb, mesh, lit,
                          object.shading == Shading::kPhong ? shading::ShadingMode::kPhong
                                                            : shading::ShadingMode::kGouraud);
      }
      continue;
    }
    vertices.clear();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      vertices.push_back({mesh.positions[i], mesh.colors.empty() ? glm::vec4(1) : mesh.colors[i]});
    }
    const glm::mat4 mvp = scene.camera.projection * scene.camera.view * object.model;
    const glm::vec4 tint = object.color;
    pipeline::DrawCall<MeshVertex> call;
    call.vertices = vertices;
    call.indices = mesh.indices;
    renderer.draw(
        fb, call,
        [mvp, tint](const MeshVertex& v) {
          pipeline::ShadedVertex<4> out;
          out.position = mvp * glm::vec4(v.position, 1);
          const glm::vec4 c = v.color * tint;
          out.varyings = {c.r, c.g, c.b, c.a};
          return out;
        },
        [](const pipeline::Fragment<4>& f, glm::vec4& color) {
          color = {f.varyings[0], f.varyings[1], f.varyings[2], f.varyings[3]};
          return true;
        });
  }
  fb.resolve();
  return std::move(fb.color());
}

}  // namespace facet::scene
