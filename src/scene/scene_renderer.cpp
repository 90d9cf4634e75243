// The scene's draw calls.
#include "facet/scene/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/any_image.hpp"
#include "facet/core/error.hpp"
#include "facet/core/transfer.hpp"
#include "facet/geom/normals.hpp"
#include "facet/pipeline/accumulation_buffer.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/shading/bump_mapping.hpp"
#include "facet/shading/environment_mapping.hpp"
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
    if (scene.shadows) prepare_shadows(*scene.shadows, lights);
    if (scene.projector) prepare_projector(*scene.projector, lights);
  }

  void draw(const Object& object, bool sort_triangles) {
    const glm::mat4 modelview = scene_.camera.view * object.model;
    units_.clear();
    for (const ObjectTexture& t : object.textures)
      units_.push_back(
          {t.rendered ? rendered(t).get() : t.texture.get(), t.sampler, t.function, t.env_color});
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
    if (object.environment) {
      draw_environment_mapped(object);
      return;
    }
    if (object.bump) {
      shading::BumpMap bump;
      bump.texture = object.bump->texture;
      bump.sampler = object.bump->sampler;
      bump.method =
          object.bump->normal_map ? shading::BumpMethod::kNormalMap : shading::BumpMethod::kHeight;
      bump.scale = object.bump->scale;
      shading::draw_bump_mapped(renderer_, fb_, *mesh, shading::LitProgram(lit_), bump, units_);
      return;
    }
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
  // A rendered view's texture for this frame: the scene from its camera, without the objects
  // that show rendered views.
  std::shared_ptr<const pipeline::Texture> rendered(const ObjectTexture& t) {
    auto& cached = rendered_[&t];
    if (cached) return cached;
    Scene view = scene_;
    view.width = t.rendered->width;
    view.height = t.rendered->height;
    view.camera = {t.rendered->view, t.rendered->projection};
    std::erase_if(view.objects, [](const Object& o) {
      return std::any_of(o.textures.begin(), o.textures.end(),
                         [](const ObjectTexture& u) { return u.rendered.has_value(); });
    });
    RenderOptions options;
    options.threads = renderer_.threads();
    cached = std::make_shared<const pipeline::Texture>(
        pipeline::texture_from_image(ByteImageView(render_scene(view, options))));
    return cached;
  }

  void draw_environment_mapped(const Object& object) {
    const ObjectEnvironment& env = *object.environment;
    const glm::mat3 eye_to_world = glm::mat3(glm::inverse(scene_.camera.view));
    std::shared_ptr<const pipeline::Texture> cube = env.cube;
    if (!cube && !env.sphere) {
      const geom::Bounds3 b = object.mesh->bounds();
      const glm::vec4 c = object.model * glm::vec4(0.5f * (b.min + b.max), 1);
      cube = render_cube_map(scene_, glm::vec3(c) / c.w, env.size, &object, renderer_.threads());
    }
    shading::Environment e;
    e.cube = cube;
    if (env.sphere_map) {
      // A sphere map covers every direction on a disc: twice the cube's side keeps its detail.
      e.sphere = env.sphere ? env.sphere
                            : std::make_shared<const pipeline::Texture>(
                                  shading::sphere_map_from_cube(*cube, eye_to_world, 2 * env.size));
    }
    e.sampler.min_filter = pipeline::TextureFilter::kLinearMipmapLinear;
    e.sampler.wrap_s = e.sampler.wrap_t = pipeline::TextureWrap::kClampToEdge;
    e.reflectivity = env.reflectivity;
    e.refraction_ratio = env.refraction_ratio;
    e.eye_to_world = eye_to_world;
    shading::draw_environment_mapped(renderer_, fb_, *object.mesh, shading::LitProgram(lit_), e);
  }

  // The depth pass from the shadowing light over every opaque object.
  void prepare_shadows(const Shadows& shadows, const std::vector<SceneLight>& lights) {
    if (shadows.light < 0 || shadows.light >= static_cast<int>(lights.size()))
      throw_invalid_argument("shadows.light", shadows.light, "must name one of the lights");
    const glm::mat4 eye_to_world = glm::inverse(scene_.camera.view);
    const SceneLight& l = lights[static_cast<std::size_t>(shadows.light)];
    const shading::Light world = l.in_eye_space ? shading::to_eye(l.light, eye_to_world) : l.light;
    std::vector<shading::ShadowCaster> casters;
    geom::Bounds3 box{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (const Object& o : scene_.objects) {
      if (!o.casts_shadow || o.translucent() || o.mesh->positions.empty()) continue;
      casters.push_back({o.mesh.get(), o.model});
      const geom::Bounds3 b = o.mesh->bounds();
      for (int c = 0; c < 8; ++c) {
        const glm::vec4 corner =
            o.model * glm::vec4(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y,
                                c & 4 ? b.max.z : b.min.z, 1);
        box.min = glm::min(box.min, glm::vec3(corner) / corner.w);
        box.max = glm::max(box.max, glm::vec3(corner) / corner.w);
      }
    }
    if (casters.empty()) return;
    glm::mat4 view, projection;
    shading::light_camera(world, box, view, projection);
    shadow_map_ = std::make_unique<shading::ShadowMap>(
        shading::render_shadow_map(casters, view, projection, shadows.size, shadows.filter,
                                   shadows.bias, renderer_.threads()));
    lit_.shadow = shading::ShadowReceiver{shadow_map_.get(), shadows.light, eye_to_world};
  }

  // The slide projector's matrix, from its light's position in the world.
  void prepare_projector(const SceneProjector& p, const std::vector<SceneLight>& lights) {
    if (p.light < 0 || p.light >= static_cast<int>(lights.size()))
      throw_invalid_argument("projector.light", p.light, "must name one of the lights");
    const glm::mat4 eye_to_world = glm::inverse(scene_.camera.view);
    const SceneLight& l = lights[static_cast<std::size_t>(p.light)];
    glm::vec3 position(l.light.position), at = p.at, up = p.up;
    if (l.in_eye_space) {
      position = glm::vec3(eye_to_world * glm::vec4(position, 1));
      at = glm::vec3(eye_to_world * glm::vec4(at, 1));
      up = glm::vec3(eye_to_world * glm::vec4(up, 0));
    }
    const pipeline::Texture& slide = *p.slide.texture;
    projector_ = std::make_unique<shading::Projector>();
    projector_->slide = p.slide.texture;
    projector_->sampler = p.slide.sampler;
    projector_->world_to_slide = shading::projector_matrix(
        position, at, up, p.fovy,
        static_cast<float>(slide.width()) / static_cast<float>(slide.height()));
    lit_.projector = shading::ProjectorReceiver{projector_.get(), p.light, eye_to_world};
  }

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
  std::unique_ptr<shading::ShadowMap> shadow_map_;
  std::unique_ptr<shading::Projector> projector_;
  std::map<const ObjectTexture*, std::shared_ptr<const pipeline::Texture>> rendered_;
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

// Draws the scene into a cleared framebuffer: the opaque objects, then the translucent ones.
void draw_scene(const Scene& scene, pipeline::Renderer& renderer, pipeline::Framebuffer& fb) {
  fb.clear_color(scene.background);
  fb.clear_depth(1);
  renderer.state() = {};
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
}

// The radical inverse of i in base b (the Halton sequence's coordinate).
double radical_inverse(int i, int b) noexcept {
  double f = 1, r = 0;
  for (; i > 0; i /= b) {
    f /= b;
    r += f * (i % b);
  }
  return r;
}

}  // namespace

std::shared_ptr<pipeline::Texture> render_cube_map(const Scene& scene, glm::vec3 center, int size,
                                                   const Object* exclude, int threads) {
  if (size < 4 || size > 2048)
    throw_invalid_argument("cube map size", size, "must be in [4, 2048]");
  Scene around = scene;
  around.width = around.height = size;
  around.objects.clear();
  // Lights fixed to the camera stay where the scene's camera puts them.
  const glm::mat4 eye_to_world = glm::inverse(scene.camera.view);
  around.lights = scene.lights.empty() ? default_lights() : scene.lights;
  const auto eye_light = [&](int i) {
    return i >= 0 && i < static_cast<int>(around.lights.size()) &&
           around.lights[static_cast<std::size_t>(i)].in_eye_space;
  };
  if (around.projector && eye_light(around.projector->light)) {  // its aim goes with its light
    around.projector->at = glm::vec3(eye_to_world * glm::vec4(around.projector->at, 1));
    around.projector->up = glm::vec3(eye_to_world * glm::vec4(around.projector->up, 0));
  }
  for (SceneLight& l : around.lights)
    if (l.in_eye_space) l = {shading::to_eye(l.light, eye_to_world), false};
  for (const Object& o : scene.objects) {
    if (&o == exclude) continue;
    Object copy = o;
    if (copy.environment) {
      copy.environment.reset();
      copy.shading = Shading::kPhong;
    }
    around.objects.push_back(std::move(copy));
  }
  // The faces' cameras: looking along each axis with GL's up vectors, so that the rendered
  // image (row 0 at the bottom) is the face as GL's table reads it.
  const glm::vec3 forward[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  // The view's own scale: near and far from the scene's extent.
  float extent = 1;
  for (const Object& o : around.objects) {
    const geom::Bounds3 b = o.mesh->bounds();
    for (int c = 0; c < 8; ++c) {
      const glm::vec4 corner =
          o.model * glm::vec4(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y,
                              c & 4 ? b.max.z : b.min.z, 1);
      extent = std::max(extent, glm::length(glm::vec3(corner) / corner.w - center));
    }
  }
  around.camera.projection =
      glm::perspective(glm::radians(90.0f), 1.0f, 1e-3f * extent, 2 * extent);
  auto cube = std::make_shared<pipeline::Texture>(pipeline::TextureTarget::kCubeMap,
                                                  pipeline::TextureFormat::kRgba32f);
  pipeline::Framebuffer fb(
      size, size, pipeline::FramebufferFormat{.colors = {pipeline::ColorFormat::kRgba32F}});
  pipeline::Renderer renderer(threads);
  for (int f = 0; f < pipeline::kCubeFaces; ++f) {
    around.camera.view = glm::lookAt(center, center + forward[f], up[f]);
    draw_scene(around, renderer, fb);
    const ImageRgbaF32& image = fb.color_f32();
    cube->set_image(0, size, size, 1,
                    std::span<const float>(&image.pixels()[0][0], image.pixel_count() * 4),
                    static_cast<pipeline::CubeFace>(f));
  }
  cube->generate_mipmaps();
  return cube;
}

glm::vec2 jitter_offset(int i, int n) noexcept {
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  if (k * k == n)
    return {(static_cast<float>(i % k) + 0.5f) / static_cast<float>(k) - 0.5f,
            (static_cast<float>(i / k) + 0.5f) / static_cast<float>(k) - 0.5f};
  return {static_cast<float>(radical_inverse(i + 1, 2)) - 0.5f,
          static_cast<float>(radical_inverse(i + 1, 3)) - 0.5f};
}

glm::vec2 lens_offset(int i, int n) noexcept {
  if (n <= 1) return {0, 0};
  constexpr double kGoldenAngle = 2.399963229728653;  // π(3 − √5)
  const double r = std::sqrt((i + 0.5) / n), a = i * kGoldenAngle;
  return {static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))};
}

Scene pass_scene(const Scene& scene, const Accumulation& a, int i) {
  Scene s = scene;
  const int n = std::max(a.passes, 1);
  glm::mat4& p = s.camera.projection;
  if (a.jitter) {
    // A translation in normalized device coordinates applied after the projection: 2/width per
    // pixel, scaled by w so that it holds at every depth.
    const glm::vec2 d = jitter_offset(i, n);
    const float dx = 2 * d.x / static_cast<float>(scene.width),
                dy = 2 * d.y / static_cast<float>(scene.height);
    p = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0),
                  glm::vec4(dx, dy, 0, 1)) *
        p;
  }
  if (a.aperture > 0) {
    // The eye moves by o across the lens; the frustum is sheared so that eye depth
    // −focal_distance maps where it did: x_ndc·(−z) = P00·(x − ox) + P20'·z at z = −focus
    // gives P20' = P20 − P00·ox/focus (and likewise for y).
    const glm::vec2 o = 0.5f * a.aperture * lens_offset(i, n);
    s.camera.view = glm::translate(glm::mat4(1), glm::vec3(-o, 0)) * s.camera.view;
    p[2][0] -= p[0][0] * o.x / a.focal_distance;
    p[2][1] -= p[1][1] * o.y / a.focal_distance;
    // The same shear for the translation column of an orthographic projection is none: the
    // shift leaves parallel rays parallel, so depth of field needs a perspective camera.
  }
  if (a.motion_blur) {
    const float t = (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
    for (Object& o : s.objects) {
      if (!o.motion) continue;
      o.model = o.model * glm::translate(glm::mat4(1), t * o.motion->translate);
      if (o.motion->rotate_degrees != 0)
        o.model =
            glm::rotate(o.model, glm::radians(t * o.motion->rotate_degrees), o.motion->rotate_axis);
    }
  }
  return s;
}

ImageRgba8 render_scene(const Scene& scene, const RenderOptions& options) {
  if (options.encoding == OutputEncoding::kGamma && !(options.gamma > 0 && options.gamma <= 10))
    throw_invalid_argument("gamma", options.gamma, "must be in (0, 10]");
  const Accumulation& a = options.accumulation;
  if (a.passes < 1 || a.passes > 256)
    throw_invalid_argument("accumulation passes", a.passes, "must be in [1, 256]");
  if (!(a.aperture >= 0) || !(a.focal_distance > 0))
    throw_invalid_argument("depth of field", a.aperture,
                           "needs an aperture ≥ 0 and a focal distance > 0");
  const bool accumulate = a.passes > 1;
  if (options.convolution) options.convolution->validate();
  pipeline::FramebufferFormat format;
  format.samples = options.samples;
  // Float colour for an encoding (which then loses no precision) and for the passes of an
  // accumulation or a convolution (each added unrounded).
  const bool f32 = options.encoding != OutputEncoding::kLinear || accumulate || options.convolution;
  if (f32) format.colors = {pipeline::ColorFormat::kRgba32F};
  pipeline::Framebuffer fb(scene.width, scene.height, format);
  pipeline::Renderer renderer(options.threads);
  if (!accumulate) draw_scene(scene, renderer, fb);
  // The finished image: fb, or a single-sampled float copy where the accumulation buffer must
  // RETURN its result into one (RETURN cannot write a multisampled float attachment).
  pipeline::Framebuffer* image = &fb;
  std::optional<pipeline::Framebuffer> single;
  if (accumulate || (options.convolution && fb.samples() > 1)) {
    pipeline::AccumulationBuffer accum(scene.width, scene.height);
    if (accumulate) {
      const float weight = 1.0f / static_cast<float>(a.passes);
      for (int i = 0; i < a.passes; ++i) {
        draw_scene(pass_scene(scene, a, i), renderer, fb);
        accum.apply(i == 0 ? pipeline::AccumOp::kLoad : pipeline::AccumOp::kAccum, weight, fb);
      }
    } else {
      accum.apply(pipeline::AccumOp::kLoad, 1, fb);  // the samples' average
    }
    if (fb.samples() > 1) {
      single.emplace(scene.width, scene.height,
                     pipeline::FramebufferFormat{.colors = {pipeline::ColorFormat::kRgba32F}});
      image = &*single;
    }
    accum.apply(pipeline::AccumOp::kReturn, 1, *image);
  }
  if (options.convolution) pipeline::convolve(*options.convolution, *image);
  if (options.encoding != OutputEncoding::kLinear) return encode(image->color_f32(), options);
  if (f32) return to_rgba8(image->color_f32().view());
  return std::move(fb.color());
}

}  // namespace facet::scene
