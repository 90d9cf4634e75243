// The scene's draw calls.
#include "facet/scene/scene_renderer.hpp"

#include "facet/pipeline/renderer.hpp"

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
  std::vector<MeshVertex> vertices;
  for (const Object& object : scene.objects) {
    const geom::Mesh& mesh = *object.mesh;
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
