// Draws with the current GLSL program (GL 2.0 §2.15): the fixed-function state the shaders
// read (gl_ModelViewMatrix, gl_LightSource[] …, GLSL 1.10 §7.5) written into the program's
// uniform slots, each vertex's attributes — generic ones from their arrays or current values,
// the fixed-function ones (gl_Vertex, gl_Color …) from the vertex source — into the vertex
// stage's inputs, and the draw handed to glsl::draw on the context's renderer.
#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "facet/gl/context.hpp"
#include "facet/glsl/program_draw.hpp"
#include "facet/pipeline/cube_map.hpp"
#include "facet/pipeline/sampler.hpp"

namespace facet::gl {

namespace {

// Where a vertex input's value comes from.
enum class Source : std::uint8_t {
  kGeneric,
  kPosition,
  kNormal,
  kColor,
  kSecondaryColor,
  kFogCoord,
  kTexCoord,  // unit in `unit`
  kNone,      // gl_VertexID and gl_InstanceID: the draw's to fill
};

struct Input {
  Source source = Source::kGeneric;
  int location = 0;  // a generic attribute's (and generic 0 for gl_Vertex)
  int unit = 0;
  std::uint32_t slot = 0;
  int components = 4;  // the input's slots per location (a matrix takes several locations)
  int locations = 1;
};

struct Fetch {
  const VertexSource* vertices;
  const Context* context;
  std::vector<Input> inputs;
};

void put(std::uint32_t* inputs, std::uint32_t slot, int lane, float x) {
  inputs[static_cast<std::size_t>(slot) * glsl::kMaxLanes + static_cast<std::size_t>(lane)] =
      std::bit_cast<std::uint32_t>(x);
}

void put_vector(std::uint32_t* inputs, const Input& in, int lane, const glm::vec4& v) {
  for (int k = 0; k < in.components; ++k)
    put(inputs, in.slot + static_cast<std::uint32_t>(k), lane, v[k]);
}

// Input `in`'s attribute at location `location` (a generic one) of vertices first + l into
// lanes l < count, its slots from `slot` on: from its array, else (location 0) the vertex's
// position, else the current value.
void fetch_generic(const Fetch& f, const Input& in, int location, std::uint32_t slot,
                   std::size_t first, int count, int instance, std::uint32_t* inputs) {
  std::uint32_t* const out = inputs + static_cast<std::size_t>(slot) * glsl::kMaxLanes;
  if (f.vertices->generic(first, count, instance, location, in.components, out, glsl::kMaxLanes))
    return;
  const auto put_words = [&](int lane, const std::uint32_t* words) {
    for (int k = 0; k < in.components; ++k)
      out[static_cast<std::size_t>(k) * glsl::kMaxLanes + static_cast<std::size_t>(lane)] =
          words[k];
  };
  if (location == 0 && f.vertices->has_positions()) {
    // Generic attribute 0 aliases the vertex (GL 2.0 §2.7): glVertex's position, or the vertex
    // array's.
    for (int l = 0; l < count; ++l) {
      const glm::vec4 p = (*f.vertices)(first + static_cast<std::size_t>(l), instance).position;
      std::uint32_t words[4];
      for (int k = 0; k < 4; ++k) words[k] = std::bit_cast<std::uint32_t>(p[k]);
      put_words(l, words);
    }
    return;
  }
  const auto& current = f.context->generic_attribs[static_cast<std::size_t>(location)];
  for (int l = 0; l < count; ++l) put_words(l, current.data());
}

// glsl::FetchVertices: the generic attributes an input at a time, over all the lanes; the
// fixed-function ones (gl_Color …) a vertex at a time, each vertex read once for all of them.
void fetch_vertices(const void* context, std::size_t first, int count, int instance,
                    std::uint32_t* inputs) {
  const Fetch& f = *static_cast<const Fetch*>(context);
  // (Generic attribute 0 is the vertex where its array is on: GL 2.0 §2.7.)
  const bool own_positions = f.vertices->has_generic(0);
  bool fixed_inputs = false;
  for (const Input& in : f.inputs) {
    if (in.source == Source::kGeneric) {
      for (int l = 0; l < in.locations; ++l)
        fetch_generic(f, in, in.location + l,
                      in.slot + static_cast<std::uint32_t>(l * in.components), first, count,
                      instance, inputs);
    } else if (in.source == Source::kPosition && own_positions) {
      fetch_generic(f, in, 0, in.slot, first, count, instance, inputs);
    } else if (in.source != Source::kNone) {
      fixed_inputs = true;
    }
  }
  if (!fixed_inputs) return;
  for (int lane = 0; lane < count; ++lane) {
    const FixedVertex v = (*f.vertices)(first + static_cast<std::size_t>(lane), instance);
    for (const Input& in : f.inputs) {
      switch (in.source) {
        case Source::kPosition:
          if (!own_positions) put_vector(inputs, in, lane, v.position);
          break;
        case Source::kNormal:
          put_vector(inputs, in, lane, glm::vec4(v.normal, 0));
          break;
        case Source::kColor:
          put_vector(inputs, in, lane, v.color);
          break;
        case Source::kSecondaryColor:
          put_vector(inputs, in, lane, v.secondary_color);
          break;
        case Source::kFogCoord:
          put_vector(inputs, in, lane, glm::vec4(v.fog_coord, 0, 0, 1));
          break;
        case Source::kTexCoord:
          put_vector(inputs, in, lane,
                     in.unit < kMaxTextureUnits ? v.tex_coords[static_cast<std::size_t>(in.unit)]
                                                : glm::vec4(0, 0, 0, 1));
          break;
        case Source::kGeneric:
        case Source::kNone:
          break;
      }
    }
  }
}

std::vector<Input> inputs_of(const glsl::Program& p) {
  std::vector<Input> inputs;
  for (const glsl::Variable& v : p.vertex().inputs) {
    Input in;
    in.slot = v.slot;
    in.components = v.rows;
    in.locations = v.columns * std::max(v.array_size, 1);
    const std::string_view n = v.name;
    if (n == "gl_Vertex") {
      in.source = Source::kPosition;
    } else if (n == "gl_Normal") {
      in.source = Source::kNormal;
    } else if (n == "gl_Color") {
      in.source = Source::kColor;
    } else if (n == "gl_SecondaryColor") {
      in.source = Source::kSecondaryColor;
    } else if (n == "gl_FogCoord") {
      in.source = Source::kFogCoord;
    } else if (n.starts_with("gl_MultiTexCoord")) {
      in.source = Source::kTexCoord;
      in.unit = n.back() - '0';
    } else if (v.builtin()) {
      in.source = Source::kNone;
    } else {
      in.location = p.attribute_location(v.name);
    }
    inputs.push_back(in);
  }
  return inputs;
}

// Writes the fixed-function state a built-in uniform names into `slots` at the variable's.
class BuiltinUniforms {
 public:
  BuiltinUniforms(const Context& c) : c_(c) {
    modelview_ = c.modelview();
    projection_ = c.projection();
    mvp_ = projection_ * modelview_;
    normal_ = glm::inverseTranspose(glm::mat3(modelview_));
  }

  void write(const glsl::Variable& v, std::vector<std::uint32_t>& slots) const {
    std::uint32_t* out = slots.data() + v.slot;
    const std::string_view n = v.name;
    const auto mat4 = [&](const glm::mat4& m) { std::memcpy(out, &m[0][0], 64); };
    const auto mat3 = [&](const glm::mat3& m) { std::memcpy(out, &m[0][0], 36); };
    const auto vec = [&](const glm::vec4& x, int components) {
      std::memcpy(out, &x[0], 4 * static_cast<std::size_t>(components));
    };
    const auto scalar = [&](float x) { std::memcpy(out, &x, 4); };
    if (n == "gl_ModelViewMatrix") return mat4(modelview_);
    if (n == "gl_ProjectionMatrix") return mat4(projection_);
    if (n == "gl_ModelViewProjectionMatrix") return mat4(mvp_);
    if (n == "gl_NormalMatrix") return mat3(normal_);
    if (n == "gl_ModelViewMatrixInverse") return mat4(glm::inverse(modelview_));
    if (n == "gl_ProjectionMatrixInverse") return mat4(glm::inverse(projection_));
    if (n == "gl_ModelViewProjectionMatrixInverse") return mat4(glm::inverse(mvp_));
    if (n == "gl_ModelViewMatrixTranspose") return mat4(glm::transpose(modelview_));
    if (n == "gl_ProjectionMatrixTranspose") return mat4(glm::transpose(projection_));
    if (n == "gl_ModelViewProjectionMatrixTranspose") return mat4(glm::transpose(mvp_));
    if (n == "gl_ModelViewMatrixInverseTranspose") return mat4(glm::inverseTranspose(modelview_));
    if (n == "gl_ProjectionMatrixInverseTranspose") return mat4(glm::inverseTranspose(projection_));
    if (n == "gl_ModelViewProjectionMatrixInverseTranspose")
      return mat4(glm::inverseTranspose(mvp_));
    if (n == "gl_TextureMatrix") {
      for (int u = 0; u < std::max(v.array_size, 1); ++u) {
        const glm::mat4 m = u < kMaxTextureUnits ? c_.texture_matrix(u) : glm::mat4(1);
        std::memcpy(out + 16 * u, &m[0][0], 64);
      }
      return;
    }
    if (n == "gl_LightModel.ambient") return vec(c_.lighting.model_ambient, 4);
    if (n.starts_with("gl_LightSource[")) return light(n, vec, scalar);
    if (n.starts_with("gl_FrontMaterial.") || n.starts_with("gl_BackMaterial.")) {
      const MaterialState& m = c_.lighting.materials[n.starts_with("gl_Back") ? 1 : 0];
      const std::string_view member = n.substr(n.find('.') + 1);
      if (member == "ambient") return vec(m.ambient, 4);
      if (member == "diffuse") return vec(m.diffuse, 4);
      if (member == "specular") return vec(m.specular, 4);
      if (member == "emission") return vec(m.emission, 4);
      if (member == "shininess") return scalar(m.shininess);
      return;
    }
    if (n == "gl_FrontLightModelProduct.sceneColor" || n == "gl_BackLightModelProduct.sceneColor") {
      const MaterialState& m = c_.lighting.materials[n.starts_with("gl_Back") ? 1 : 0];
      return vec(m.emission + m.ambient * c_.lighting.model_ambient, 4);
    }
    if (n.starts_with("gl_FrontLightProduct[") || n.starts_with("gl_BackLightProduct[")) {
      const MaterialState& m = c_.lighting.materials[n.starts_with("gl_Back") ? 1 : 0];
      const LightState& l = c_.lighting.lights[static_cast<std::size_t>(index_in(n))];
      const std::string_view member = n.substr(n.find('.') + 1);
      if (member == "ambient") return vec(m.ambient * l.ambient, 4);
      if (member == "diffuse") return vec(m.diffuse * l.diffuse, 4);
      if (member == "specular") return vec(m.specular * l.specular, 4);
      return;
    }
    if (n == "gl_Point.size") return scalar(c_.point.size);
    if (n == "gl_Point.sizeMin") return scalar(c_.point.size_min);
    if (n == "gl_Point.sizeMax") return scalar(c_.point.size_max);
    if (n == "gl_DepthRange.near") return scalar(static_cast<float>(c_.viewport.near));
    if (n == "gl_DepthRange.far") return scalar(static_cast<float>(c_.viewport.far));
    if (n == "gl_DepthRange.diff")
      return scalar(static_cast<float>(c_.viewport.far - c_.viewport.near));
    if (n == "gl_Fog.color") return vec(c_.fog.color, 4);
    if (n == "gl_Fog.density") return scalar(c_.fog.density);
    if (n == "gl_Fog.start") return scalar(c_.fog.start);
    if (n == "gl_Fog.end") return scalar(c_.fog.end);
    if (n == "gl_Fog.scale") return scalar(1.0f / (c_.fog.end - c_.fog.start));
    // Others (clip planes, texture environment colours, eye planes) read 0 for now.
  }

 private:
  static int index_in(std::string_view n) {
    const std::size_t open = n.find('[');
    int i = 0;
    for (std::size_t k = open + 1; k < n.size() && n[k] != ']'; ++k) i = 10 * i + (n[k] - '0');
    return std::clamp(i, 0, kMaxLights - 1);
  }

  template <typename Vec, typename Scalar>
  void light(std::string_view n, const Vec& vec, const Scalar& scalar) const {
    const LightState& l = c_.lighting.lights[static_cast<std::size_t>(index_in(n))];
    const std::string_view member = n.substr(n.find('.') + 1);
    if (member == "ambient") return vec(l.ambient, 4);
    if (member == "diffuse") return vec(l.diffuse, 4);
    if (member == "specular") return vec(l.specular, 4);
    if (member == "position") return vec(l.position, 4);
    if (member == "spotDirection") return vec(glm::vec4(l.spot_direction, 0), 3);
    if (member == "spotExponent") return scalar(l.spot_exponent);
    if (member == "spotCutoff") return scalar(l.spot_cutoff);
    if (member == "spotCosCutoff") return scalar(std::cos(glm::radians(l.spot_cutoff)));
    if (member == "constantAttenuation") return scalar(l.constant_attenuation);
    if (member == "linearAttenuation") return scalar(l.linear_attenuation);
    if (member == "quadraticAttenuation") return scalar(l.quadratic_attenuation);
    if (member == "halfVector") {
      // The infinite viewer's half vector: the light's direction plus (0, 0, 1), normalized.
      const glm::vec3 to_light = l.position.w != 0
                                     ? glm::normalize(glm::vec3(l.position) / l.position.w)
                                     : glm::normalize(glm::vec3(l.position));
      return vec(glm::vec4(glm::normalize(to_light + glm::vec3(0, 0, 1)), 1), 4);
    }
  }

  const Context& c_;
  glm::mat4 modelview_, projection_, mvp_;
  glm::mat3 normal_;
};

// The texture units as a program's samplers see them: for each unit and target, the texture
// bound there where it is complete, with its sampler (and the unit's level-of-detail bias, as the
// fixed-function draws take it).
class UnitTextures final : public glsl::Textures {
 public:
  explicit UnitTextures(const Context& c) {
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      const TextureUnitState& unit = c.texture.units[static_cast<std::size_t>(u)];
      for (int t = 0; t < kTextureTargets; ++t) {
        const TextureObject* object = c.textures.find(static_cast<TextureTargetIndex>(t),
                                                      unit.bound[static_cast<std::size_t>(t)]);
        if (object == nullptr) continue;
        const TextureParameters sampling = c.sampling(u, *object);
        if (!object->complete(sampling)) continue;
        Bound& b = bound_[static_cast<std::size_t>(u)][static_cast<std::size_t>(t)];
        b.texture = &object->pipeline_texture();
        b.sampler = object->sampler(sampling);
        b.sampler.lod_bias += unit.lod_bias;
      }
    }
  }

  void sample(const glsl::SampleLanes& s) const override {
    const glsl::Lookup& l = *s.lookup;
    const auto target = target_of(l.sampler);
    const auto f = [](const std::uint32_t* p, int lane) {
      return p != nullptr ? std::bit_cast<float>(p[lane]) : 0.0f;
    };
    for (int lane = 0; lane < glsl::kMaxLanes; ++lane) {
      if (!(s.lanes >> lane & 1)) continue;
      const auto unit = static_cast<std::int32_t>(s.unit[lane]);
      glm::vec4 texel{0, 0, 0, 1};
      if (unit >= 0 && unit < kMaxTextureUnits) {
        const Bound& b = bound_[static_cast<std::size_t>(unit)][static_cast<std::size_t>(target)];
        if (b.texture != nullptr) {
          glm::vec3 str{f(s.coords[0], lane), f(s.coords[1], lane), f(s.coords[2], lane)};
          // A shadow lookup's reference is the coordinate after the texture's own.
          if (l.shadow) str[l.coordinates] = f(s.reference, lane);
          const glm::vec3 dx{f(s.ddx[0], lane), f(s.ddx[1], lane), f(s.ddx[2], lane)};
          const glm::vec3 dy{f(s.ddy[0], lane), f(s.ddy[1], lane), f(s.ddy[2], lane)};
          const float lod = f(s.lod, lane);
          const pipeline::Sampler& sm = b.sampler;
          if (l.sampler == glsl::SamplerKind::kCube) {
            texel = l.explicit_lod ? pipeline::texture_cube_lod(
                                         *b.texture, sm, str,
                                         std::clamp(lod + sm.lod_bias, sm.min_lod, sm.max_lod))
                                   : pipeline::texture_cube(*b.texture, sm, str, dx, dy, lod);
          } else {
            texel = l.explicit_lod ? pipeline::texture_lod(
                                         *b.texture, sm, str,
                                         std::clamp(lod + sm.lod_bias, sm.min_lod, sm.max_lod))
                                   : pipeline::texture_grad(*b.texture, sm, str, dx, dy, lod);
          }
          // A shadow lookup gives its comparison as a luminance (GL_DEPTH_TEXTURE_MODE's
          // default).
          if (l.shadow) texel = {texel.r, texel.r, texel.r, 1};
        }
      }
      for (int k = 0; k < 4; ++k) s.out[k][lane] = std::bit_cast<std::uint32_t>(texel[k]);
    }
  }

 private:
  static TextureTargetIndex target_of(glsl::SamplerKind k) {
    switch (k) {
      case glsl::SamplerKind::k1D:
      case glsl::SamplerKind::k1DShadow:
        return TextureTargetIndex::k1d;
      case glsl::SamplerKind::k3D:
        return TextureTargetIndex::k3d;
      case glsl::SamplerKind::kCube:
        return TextureTargetIndex::kCubeMap;
      default:
        return TextureTargetIndex::k2d;
    }
  }

  struct Bound {
    const pipeline::Texture* texture = nullptr;
    pipeline::Sampler sampler;
  };
  std::array<std::array<Bound, kTextureTargets>, kMaxTextureUnits> bound_{};
};

}  // namespace

void Context::draw_program(pipeline::Primitive primitive, const VertexSource& vertices,
                           std::span<const std::uint32_t> indices, int instances) {
  if (render_mode != GL_RENDER) return;
  target_ = draw_framebuffer();
  if (target_ == nullptr) return;
  ProgramObject* object = shader_objects.program(current_program);
  if (object == nullptr || !object->linked) return;
  const glsl::Program& program = *object->program;
  std::vector<std::uint32_t> vertex_uniforms = object->vertex_uniforms;
  std::vector<std::uint32_t> fragment_uniforms = object->fragment_uniforms;
  const BuiltinUniforms builtins(*this);
  for (const glsl::Variable* v : program.builtin_uniforms(glsl::Stage::kVertex))
    builtins.write(*v, vertex_uniforms);
  for (const glsl::Variable* v : program.builtin_uniforms(glsl::Stage::kFragment))
    builtins.write(*v, fragment_uniforms);
  const Fetch fetch{&vertices, this, inputs_of(program)};
  const UnitTextures units(*this);
  glsl::ProgramDraw d;
  d.program = &program;
  d.vertex_uniforms = vertex_uniforms.data();
  d.fragment_uniforms = fragment_uniforms.data();
  d.textures = &units;
  d.fetch = &fetch_vertices;
  d.fetch_context = &fetch;
  d.vertex_count = vertices.size();
  d.first_vertex = vertices.first();
  d.indices = indices;
  d.primitive = primitive;
  d.instances = instances;
  d.program_point_size = point.program_size;
  d.max_point_size = kMaxPointSize;
  d.point_coord_lower_left = point.sprite_origin == GL_LOWER_LEFT;
  d.two_side = program_two_side;
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (!transform.clip_enabled[u]) continue;
    d.clip_planes |= 1u << i;
    d.eye_planes[u] = glm::vec4(transform.clip_planes[u]);
  }
  each_draw_buffer([&] {
    renderer_.state() = render_state();
    glsl::draw(renderer_, *target_, d);
  });
}

}  // namespace facet::gl
