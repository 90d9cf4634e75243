// The scene's draw calls.
#include "facet/scene/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "facet/core/error.hpp"
#include "facet/core/transfer.hpp"
#include "facet/geom/normals.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/shading/lit_shaders.hpp"
#include "facet/shading/textured_shaders.hpp"
#include "facet/xform/normal_matrix.hpp"

namespace facet::scene {
namespace {

struct MeshVertex {
  glm::vec3 position;
  glm::vec4 color;
};

// Unlit: the vertex colour times the tint in varyings 0–3, the eye depth (for fog) in 4.
struct UnlitVertexShader {
  glm::mat4 projection, modelview;
  glm::vec4 tint;
  pipeline::ShadedVertex<5> operator()(const MeshVertex& v) const noexcept {
    const glm::vec4 eye = modelview * glm::vec4(v.position, 1);
    const glm::vec4 c = v.color * tint;
    pipeline::ShadedVertex<5> out;
    out.position = projection * eye;
    out.varyings = {c.r, c.g, c.b, c.a, -eye.z / eye.w};
    return out;
  }
};

struct UnlitFragmentShader {
  const std::optional<shading::Fog>* fog;
  bool operator()(const pipeline::Fragment<5>& f, glm::vec4& color) const noexcept {
    color = {f.varyings[0], f.varyings[1], f.varyings[2], f.varyings[3]};
    if (*fog) color = shading::apply_fog(**fog, color, std::abs(f.varyings[4]));
    return true;
  }
};

glm::vec3 eye_point(const glm::mat4& modelview, glm::vec3 p) {
  const glm::vec4 e = modelview * glm::vec4(p, 1);
  return glm::vec3(e) / e.w;
}

// The mesh with its triangles reordered back to front: by the eye depth of their centroids,
// farthest (most negative z) first; ties keep their order.
geom::Mesh back_to_front(geom::Mesh mesh, const glm::mat4& modelview) {
  const std::size_t n = mesh.indices.size() / 3;
  std::vector<float> depth(n);
  for (std::size_t t = 0; t < n; ++t) {
    const glm::vec3 c =
        (mesh.positions[mesh.indices[3 * t]] + mesh.positions[mesh.indices[3 * t + 1]] +
         mesh.positions[mesh.indices[3 * t + 2]]) /
        3.0f;
    depth[t] = eye_point(modelview, c).z;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  std::vector<std::uint32_t> sorted;
  sorted.reserve(mesh.indices.size());
  for (std::size_t t : order)
    sorted.insert(sorted.end(), mesh.indices.begin() + 3 * t, mesh.indices.begin() + 3 * t + 3);
  mesh.indices = std::move(sorted);
  return mesh;
}

class ObjectDrawer {
 public:
  ObjectDrawer(const Scene& scene, pipeline::Renderer& renderer, pipeline::Framebuffer& fb)
      : scene_(scene), renderer_(renderer), fb_(fb) {
    // The lights in eye coordinates, for every lit object.
    const std::vector<SceneLight> defaults = default_lights();
    const std::vector<SceneLight>& lights = scene.lights.empty() ? defaults : scene.lights;
    lit_.projection = scene.camera.projection;
    lit_.model = scene.lighting;
    lit_.two_sided = scene.two_sided;
    lit_.fog = scene.fog;
    for (const SceneLight& l : lights)
      lit_.lights.push_back(l.in_eye_space ? l.light : shading::to_eye(l.light, scene.camera.view));
  }

  void draw(const Object& object, bool sort_triangles) {
    const glm::mat4 modelview = scene_.camera.view * object.model;
    units_.clear();
    for (const ObjectTexture& t : object.textures)
      units_.push_back({t.texture.get(), t.sampler, t.function, t.env_color});
    if (object.shading == Shading::kUnlit) {
      const geom::Mesh sorted =
          sort_triangles ? back_to_front(*object.mesh, modelview) : geom::Mesh{};
      const geom::Mesh& mesh = sort_triangles ? sorted : *object.mesh;
      if (units_.empty())
        draw_unlit(mesh, object, modelview);
      else
        shading::draw_textured_unlit(renderer_, fb_, mesh, units_, scene_.camera.projection,
                                     modelview, object.color, scene_.fog);
      return;
    }
    lit_.modelview = modelview;
    lit_.normal_matrix = xform::normal_matrix(modelview);
    lit_.front = lit_.back = object.material;
    shading::ShadingMode mode = object.shading == Shading::kPhong ? shading::ShadingMode::kPhong
                                                                  : shading::ShadingMode::kGouraud;
    const geom::Mesh* mesh = object.mesh.get();
    geom::Mesh faceted;
    if (object.shading == Shading::kFlat) {
      // One normal per face: every face gets its own vertices.
      faceted = *mesh;
      faceted.normals.clear();
      faceted = geom::with_vertex_normals(faceted, geom::NormalWeighting::kAngle, 0);
      mesh = &faceted;
      mode = shading::ShadingMode::kFlat;
    }
    if (sort_triangles) {
      faceted = back_to_front(*mesh, modelview);
      mesh = &faceted;
    }
    if (units_.empty())
      shading::draw_lit(renderer_, fb_, *mesh, lit_, mode);
    else
      shading::draw_textured(renderer_, fb_, *mesh, units_, shading::LitProgram(lit_), mode);
  }

 private:
  void draw_unlit(const geom::Mesh& mesh, const Object& object, const glm::mat4& modelview) {
    vertices_.clear();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      vertices_.push_back({mesh.positions[i], mesh.colors.empty() ? glm::vec4(1) : mesh.colors[i]});
    }
    pipeline::DrawCall<MeshVertex> call;
    call.vertices = vertices_;
    call.indices = mesh.indices;
    renderer_.draw(fb_, call, UnlitVertexShader{scene_.camera.projection, modelview, object.color},
                   UnlitFragmentShader{&scene_.fog});
  }

  const Scene& scene_;
  pipeline::Renderer& renderer_;
  pipeline::Framebuffer& fb_;
  shading::LitUniforms lit_;
  std::vector<MeshVertex> vertices_;
  std::vector<pipeline::TextureUnit> units_;
};

// The image encoded for display, from the float framebuffer.
ImageRgba8 encode(const ImageRgbaF32& linear, const RenderOptions& options) {
  ImageRgba8 out(linear.width(), linear.height());
  const auto channel = [&](float v) -> std::uint8_t {
    v = std::clamp(v, 0.0f, 1.0f);
    if (options.encoding == OutputEncoding::kSrgb) return srgb_encode_8(v);
    return static_cast<std::uint8_t>(std::lround(gamma_encode(v, options.gamma) * 255));
  };
  for (int y = 0; y < linear.height(); ++y) {
    for (int x = 0; x < linear.width(); ++x) {
      const glm::vec4 p = linear.at(x, y);
      out.at(x, y) = {channel(p.r), channel(p.g), channel(p.b),
                      static_cast<std::uint8_t>(std::lround(std::clamp(p.a, 0.0f, 1.0f) * 255))};
    }
  }
  return out;
}

}  // namespace

ImageRgba8 render_scene(const Scene& scene, const RenderOptions& options) {
  if (options.encoding == OutputEncoding::kGamma && !(options.gamma > 0 && options.gamma <= 10))
    throw_invalid_argument("gamma", options.gamma, "must be in (0, 10]");
  pipeline::FramebufferFormat format;
  format.samples = options.samples;
  if (options.encoding != OutputEncoding::kLinear)
    format.colors = {pipeline::ColorFormat::kRgba32F};
  pipeline::Framebuffer fb(scene.width, scene.height, format);
  fb.clear_color(scene.background);
  fb.clear_depth(1);
  pipeline::Renderer renderer(options.threads);
  renderer.state().depth_test = true;
  ObjectDrawer drawer(scene, renderer, fb);
  // The translucent objects with the eye depths of their centres.
  std::vector<std::pair<float, const Object*>> translucent;
  for (const Object& object : scene.objects) {
    if (object.translucent()) {
      const geom::Bounds3 b = object.mesh->bounds();
      translucent.emplace_back(
          eye_point(scene.camera.view * object.model, 0.5f * (b.min + b.max)).z, &object);
    } else {
      drawer.draw(object, false);
    }
  }
  if (!translucent.empty()) {
    std::stable_sort(translucent.begin(), translucent.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    pipeline::RenderState& state = renderer.state();
    state.depth_write = false;
    state.blend.enabled = true;
    state.blend.src_rgb = state.blend.src_alpha = pipeline::BlendFactor::kSrcAlpha;
    state.blend.dst_rgb = state.blend.dst_alpha = pipeline::BlendFactor::kOneMinusSrcAlpha;
    for (const auto& [depth, object] : translucent) drawer.draw(*object, true);
  }
  fb.resolve();
  if (options.encoding != OutputEncoding::kLinear) return encode(fb.color_f32(), options);
  return std::move(fb.color());
}

}  // namespace facet::scene
