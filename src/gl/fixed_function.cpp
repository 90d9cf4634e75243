// The fixed-function pipeline as Facet's pipeline runs it: the GL state turned into
// pipeline::RenderState, the vertex processing of GL 1.5 §2.10–2.14 as a vertex shader, and a
// fragment shader for the texturing and fog state (here: the interpolated primary colour), so
// that a GL draw is one Renderer draw — the same tiled, SIMD, threaded pipeline as every other
// draw in Facet.
#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/matrix.hpp>

#include "enums.hpp"
#include "facet/gl/context.hpp"
#include "facet/pipeline/color_shader.hpp"
#include "facet/shading/lighting.hpp"

namespace facet::gl {

namespace {

// Unlit vertex processing: the position to clip space by the composite of the projection and
// modelview matrices (one product, as Mesa's fixed-function program does), the current colour
// clamped to [0, 1] (GL_CLAMP_VERTEX_COLOR's default) as varyings 0–3.
struct UnlitVertexShader {
  glm::mat4 modelview_projection;

  pipeline::ShadedVertex<4> operator()(const FixedVertex& v) const noexcept {
    pipeline::ShadedVertex<4> out;
    out.position = modelview_projection * v.position;
    const glm::vec4 c = glm::clamp(v.color, 0.0f, 1.0f);
    out.varyings = {c.r, c.g, c.b, c.a};
    return out;
  }
};

// Lit vertex processing (GL 1.5 §2.14): the vertex and its normal to eye coordinates (the
// normal by the inverse transpose of the modelview matrix, then normalized or rescaled as
// GL_NORMALIZE and GL_RESCALE_NORMAL say), and the lighting equation of shading/lighting.hpp
// evaluated there with the enabled lights and the vertex's front material — its ambient and
// diffuse (or the parameter glColorMaterial names) taken from the vertex's colour when colour
// material is on. A material's lighting is prepared once per draw; with colour material, once
// per run of vertices of one colour (each worker shades with its own copy of the shader).
struct LitVertexShader {
  glm::mat4 modelview_projection;
  glm::mat4 modelview;
  glm::mat3 normal_matrix;
  bool normalize = false;
  float rescale = 1;  // GL_RESCALE_NORMAL's factor, 1 when off
  const shading::LightingModel* model;
  std::span<const shading::Light> lights;
  std::span<const std::array<MaterialState, 2>> materials;
  const std::vector<shading::SurfaceLighting>* prepared;  // one per material
  bool color_material = false;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
  bool back = false;  // lights back faces: the back material, the normal reversed

  mutable int cached_material = -1;
  mutable glm::vec4 cached_color{-1};
  mutable shading::SurfaceLighting cached;

  pipeline::ShadedVertex<4> operator()(const FixedVertex& v) const {
    pipeline::ShadedVertex<4> out;
    out.position = modelview_projection * v.position;
    glm::vec4 eye = modelview * v.position;
    if (eye.w != 0 && eye.w != 1) eye /= eye.w;
    glm::vec3 n = normal_matrix * v.normal;
    if (normalize) {
      const float length = glm::length(n);
      if (length > 0) n /= length;
    } else if (rescale != 1) {
      n *= rescale;
    }
    if (back) n = -n;
    const MaterialState& face = materials[v.material][back ? 1 : 0];
    const shading::SurfaceLighting* lighting = &(*prepared)[v.material];
    float alpha = face.diffuse.a;
    if (color_material) {
      if (static_cast<int>(v.material) != cached_material || v.color != cached_color) {
        cached = shading::prepare_lighting(*model, lights, material_of(face, &v.color));
        cached_material = v.material;
        cached_color = v.color;
      }
      lighting = &cached;
      if (color_material_mode == GL_DIFFUSE || color_material_mode == GL_AMBIENT_AND_DIFFUSE)
        alpha = v.color.a;
    }
    const simd::Vec3<float> c =
        shading::lit_color<float>(*lighting, {eye.x, eye.y, eye.z}, {n.x, n.y, n.z});
    out.varyings = {c.x, c.y, c.z, std::clamp(alpha, 0.0f, 1.0f)};
    return out;
  }

  // The material as the shading module takes it; with colour material, `color` replaces the
  // parameter(s) it tracks.
  shading::Material material_of(const MaterialState& m, const glm::vec4* color) const {
    MaterialState t = m;
    if (color != nullptr) {
      switch (color_material_mode) {
        case GL_AMBIENT:
          t.ambient = *color;
          break;
        case GL_DIFFUSE:
          t.diffuse = *color;
          break;
        case GL_SPECULAR:
          t.specular = *color;
          break;
        case GL_EMISSION:
          t.emission = *color;
          break;
        default:
          t.ambient = t.diffuse = *color;
          break;
      }
    }
    shading::Material out;
    out.ambient = glm::vec3(t.ambient);
    out.diffuse = glm::vec3(t.diffuse);
    out.specular = glm::vec3(t.specular);
    out.emission = glm::vec3(t.emission);
    out.shininess = t.shininess;
    out.alpha = t.diffuse.a;
    return out;
  }
};

// The fragment state past the colour (GL 1.5 §3.10, §4.1.4), for draws that have some: fog,
// per fragment as Mesa applies it — the fog coordinate c interpolated as varying 4 (|z| in eye
// coordinates, or the vertex's glFogCoord), the factor f of the mode (linear
// (end − c)/(end − start), exp e^(−d·c), exp² e^(−(d·c)²)) clamped to [0, 1], the colour
// f·C + (1 − f)·C_fog with its alpha kept — then the alpha test, which discards the fragment
// when its alpha fails the comparison with the reference. (Without fog or the alpha test,
// draws use VaryingColorShader, which runs in SIMD lanes.)
template <int N>
struct FixedFragmentShader {
  static_assert(N == 4 || N == 5, "colour, and with fog the fog coordinate");
  GLenum fog_mode = GL_EXP;
  float density = 1, start = 0, end = 1;
  glm::vec3 fog_color{0};
  std::optional<pipeline::CompareFunc> alpha_func;  // the alpha test, when on
  float alpha_ref = 0;
  // The alpha test compares alphas as the colour buffer keeps them, as Mesa does: rounded to
  // 8 bits for an 8-bit buffer.
  bool eight_bits = true;

  bool operator()(const pipeline::Fragment<N>& f, glm::vec4& out) const noexcept {
    const auto& v = f.varyings;
    out = {v[0], v[1], v[2], v[3]};
    if constexpr (N == 5) {
      const float c = v[4];
      float factor;
      if (fog_mode == GL_LINEAR) {
        factor = end == start ? 1.0f : (end - c) / (end - start);
      } else if (fog_mode == GL_EXP) {
        factor = std::exp(-density * c);
      } else {
        const float dc = density * c;
        factor = std::exp(-dc * dc);
      }
      factor = std::clamp(factor, 0.0f, 1.0f);
      const float k = 1 - factor;
      out = {factor * v[0] + k * fog_color.r, factor * v[1] + k * fog_color.g,
             factor * v[2] + k * fog_color.b, v[3]};
    }
    if (!alpha_func) return true;
    float a = std::clamp(out.a, 0.0f, 1.0f), ref = alpha_ref;
    if (eight_bits) {
      a = pipeline::round_to_even(a * 255.0f);
      ref = pipeline::round_to_even(ref * 255.0f);
    }
    return passes(*alpha_func, a, ref);
  }

  static bool passes(pipeline::CompareFunc func, float a, float ref) noexcept {
    using enum pipeline::CompareFunc;
    switch (func) {
      case kNever:
        return false;
      case kLess:
        return a < ref;
      case kEqual:
        return a == ref;
      case kLessEqual:
        return a <= ref;
      case kGreater:
        return a > ref;
      case kNotEqual:
        return a != ref;
      case kGreaterEqual:
        return a >= ref;
      default:
        return true;
    }
  }
};

template <typename Shaded>
struct VaryingCount;
template <int N>
struct VaryingCount<pipeline::ShadedVertex<N>> {
  static constexpr int value = N;
};

// A vertex shader's output with the fog coordinate after it (varying 4).
template <typename VertexShader>
struct FogCoordinate {
  VertexShader inner;
  glm::mat4 modelview;
  bool from_attribute = false;  // GL_FOG_COORD_SRC is GL_FOG_COORD

  pipeline::ShadedVertex<5> operator()(const FixedVertex& v) const {
    const pipeline::ShadedVertex<4> s = inner(v);
    pipeline::ShadedVertex<5> out;
    out.position = s.position;
    for (std::size_t i = 0; i < 4; ++i) out.varyings[i] = s.varyings[i];
    out.varyings[4] = from_attribute ? v.fog_coord : std::abs((modelview * v.position).z);
    return out;
  }
};

pipeline::StencilFace stencil_face(const StencilFaceState& s) {
  pipeline::StencilFace f;
  f.func = *compare_func(s.func);
  f.ref = static_cast<std::uint8_t>(std::clamp(s.ref, 0, 255));
  f.value_mask = static_cast<std::uint8_t>(s.value_mask);
  f.write_mask = static_cast<std::uint8_t>(s.write_mask);
  f.stencil_fail = *stencil_op(s.fail);
  f.depth_fail = *stencil_op(s.depth_fail);
  f.depth_pass = *stencil_op(s.depth_pass);
  return f;
}

pipeline::CullMode cull_mode(GLenum face) {
  switch (face) {
    case GL_FRONT:
      return pipeline::CullMode::kFront;
    case GL_FRONT_AND_BACK:
      return pipeline::CullMode::kFrontAndBack;
    default:
      return pipeline::CullMode::kBack;
  }
}

}  // namespace

pipeline::RenderState Context::render_state() const {
  pipeline::RenderState s;
  s.viewport = {viewport.x,
                viewport.y,
                viewport.width,
                viewport.height,
                static_cast<float>(viewport.near),
                static_cast<float>(viewport.far)};
  // A zero-sized viewport draws nothing in GL; the pipeline reads zero as "the whole
  // framebuffer", so it gets a rectangle outside every framebuffer instead.
  if (viewport.width == 0 || viewport.height == 0) s.viewport = {-2, -2, 1, 1, 0, 1};
  if (scissor.test)
    s.scissor = pipeline::ScissorRect{scissor.x, scissor.y, scissor.width, scissor.height};
  s.cull = polygon.cull ? cull_mode(polygon.cull_face) : pipeline::CullMode::kNone;
  s.front_face = polygon.front_face == GL_CW ? pipeline::FrontFace::kClockwise
                                             : pipeline::FrontFace::kCounterClockwise;
  s.provoking_vertex = pipeline::ProvokingVertex::kLast;
  s.polygon_mode = *polygon_mode(polygon.front_mode);
  s.polygon_offset = {polygon.offset_factor, polygon.offset_units, polygon.offset_fill,
                      polygon.offset_line, polygon.offset_point};
  s.line_width = line.width;
  s.point_size = point.size;
  s.line_smooth = line.smooth;
  s.point_smooth = point.smooth;
  // Without a depth buffer the depth test always passes and nothing is written (GL 1.5 §4.1.5);
  // the same for the stencil test (§4.1.5).
  s.depth_test = depth.test && config_.depth_bits > 0;
  s.depth_write = depth.write_mask;
  s.depth_func = *compare_func(depth.func);
  s.stencil.enabled = stencil.test && config_.stencil_bits > 0;
  s.stencil.front = stencil_face(stencil.front);
  s.stencil.back = stencil_face(stencil.back);
  s.blend.enabled = color_buffer.blend;
  s.blend.src_rgb = *blend_factor(color_buffer.blend_src_rgb);
  s.blend.dst_rgb = *blend_factor(color_buffer.blend_dst_rgb);
  s.blend.src_alpha = *blend_factor(color_buffer.blend_src_alpha);
  s.blend.dst_alpha = *blend_factor(color_buffer.blend_dst_alpha);
  s.blend.rgb = *blend_equation(color_buffer.blend_equation_rgb);
  s.blend.alpha = *blend_equation(color_buffer.blend_equation_alpha);
  s.blend.constant = color_buffer.blend_color;
  if (color_buffer.logic_op) s.logic_op = logic_op(color_buffer.logic_op_mode);
  s.color_mask = color_buffer.color_mask;
  return s;
}

void Context::draw(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
                   std::span<const std::uint32_t> indices) {
  if (framebuffer_ == nullptr || vertices.empty()) return;
  if (!drawing_immediate_) draw_materials_.assign(1, lighting.materials);
  if (lighting.lighting) {
    // The enabled lights, in eye coordinates already, and each material's lighting.
    shading::LightingModel model;
    model.global_ambient = glm::vec3(lighting.model_ambient);
    model.local_viewer = lighting.local_viewer;
    std::vector<shading::Light> lights;
    for (const LightState& l : lighting.lights) {
      if (!l.enabled) continue;
      shading::Light light;
      light.position = l.position;
      light.ambient = glm::vec3(l.ambient);
      light.diffuse = glm::vec3(l.diffuse);
      light.specular = glm::vec3(l.specular);
      light.constant_attenuation = l.constant_attenuation;
      light.linear_attenuation = l.linear_attenuation;
      light.quadratic_attenuation = l.quadratic_attenuation;
      light.spot_direction = l.spot_direction;
      light.spot_cutoff = l.spot_cutoff;
      light.spot_exponent = l.spot_exponent;
      lights.push_back(light);
    }
    LitVertexShader vs{};
    vs.modelview_projection = projection() * modelview();
    vs.modelview = modelview();
    const glm::mat3 inverse = glm::inverse(glm::mat3(modelview()));
    vs.normal_matrix = glm::transpose(inverse);
    vs.normalize = transform.normalize;
    if (transform.rescale_normal && !transform.normalize) {
      const float k = std::sqrt(inverse[0][2] * inverse[0][2] + inverse[1][2] * inverse[1][2] +
                                inverse[2][2] * inverse[2][2]);
      vs.rescale = k > 0 ? 1 / k : 1;
    }
    vs.model = &model;
    vs.lights = lights;
    vs.materials = draw_materials_;
    std::vector<shading::SurfaceLighting> prepared;
    prepared.reserve(draw_materials_.size());
    for (const auto& m : draw_materials_)
      prepared.push_back(shading::prepare_lighting(model, lights, vs.material_of(m[0], nullptr)));
    vs.prepared = &prepared;
    vs.color_material = lighting.color_material && lighting.color_material_face != GL_BACK;
    vs.color_material_mode = lighting.color_material_mode;
    if (!lighting.two_side) {
      draw_with(primitive, vertices, indices, vs, static_cast<const LitVertexShader*>(nullptr));
      return;
    }
    // Two-sided lighting: back faces lit with the back material and the normal reversed.
    LitVertexShader back_vs = vs;
    back_vs.back = true;
    std::vector<shading::SurfaceLighting> back_prepared;
    back_prepared.reserve(draw_materials_.size());
    for (const auto& m : draw_materials_)
      back_prepared.push_back(
          shading::prepare_lighting(model, lights, vs.material_of(m[1], nullptr)));
    back_vs.prepared = &back_prepared;
    back_vs.color_material = lighting.color_material && lighting.color_material_face != GL_FRONT;
    draw_with(primitive, vertices, indices, vs, &back_vs);
    return;
  }
  const UnlitVertexShader unlit{projection() * modelview()};
  draw_with(primitive, vertices, indices, unlit, static_cast<const UnlitVertexShader*>(nullptr));
}

template <typename VertexShader>
void Context::draw_with(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
                        std::span<const std::uint32_t> indices, const VertexShader& front,
                        const VertexShader* back) {
  std::optional<pipeline::CompareFunc> alpha;
  if (color_buffer.alpha_test) alpha = compare_func(color_buffer.alpha_func);
  if (!fog.enabled) {
    if (!alpha)
      return draw_faces(primitive, vertices, indices, front, back,
                        pipeline::VaryingColorShader<4>{});
    FixedFragmentShader<4> fs;
    fs.alpha_func = alpha;
    fs.alpha_ref = color_buffer.alpha_ref;
    fs.eight_bits = framebuffer_->color_format(0) == pipeline::ColorFormat::kRgba8;
    return draw_faces(primitive, vertices, indices, front, back, fs);
  }
  const bool attribute = fog.coord_src == GL_FOG_COORD;
  const FogCoordinate<VertexShader> fogged_front{front, modelview(), attribute};
  std::optional<FogCoordinate<VertexShader>> fogged_back;
  if (back != nullptr) fogged_back = FogCoordinate<VertexShader>{*back, modelview(), attribute};
  FixedFragmentShader<5> fs;
  fs.fog_mode = fog.mode;
  fs.density = fog.density;
  fs.start = fog.start;
  fs.end = fog.end;
  fs.fog_color = glm::vec3(fog.color);
  fs.alpha_func = alpha;
  fs.alpha_ref = color_buffer.alpha_ref;
  fs.eight_bits = framebuffer_->color_format(0) == pipeline::ColorFormat::kRgba8;
  draw_faces(primitive, vertices, indices, fogged_front, fogged_back ? &*fogged_back : nullptr, fs);
}

template <typename VertexShader, typename FragmentShader>
void Context::draw_faces(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
                         std::span<const std::uint32_t> indices, const VertexShader& front,
                         const VertexShader* back, const FragmentShader& fs) {
  constexpr int N =
      VaryingCount<std::remove_cvref_t<decltype(front(std::declval<const FixedVertex&>()))>>::value;
  pipeline::RenderState state = render_state();
  pipeline::VaryingLayout<N> layout;
  // Flat shading takes the colour from the provoking vertex; the fog coordinate is interpolated.
  if (lighting.shade_model == GL_FLAT)
    for (int i = 0; i < 4; ++i)
      layout.modes[static_cast<std::size_t>(i)] = pipeline::Interpolation::kFlat;
  const pipeline::DrawCall<FixedVertex> call{vertices, indices, primitive};
  // Front and back faces differ where two-sided lighting shades them apart (`back`) or their
  // polygon modes differ (the pipeline has one for both): then the front faces are drawn in one
  // pass and the back faces in another, each culling the other faces.
  const bool polygons = !is_point_primitive(primitive) && !is_line_primitive(primitive);
  if (!polygons || (back == nullptr && polygon.front_mode == polygon.back_mode)) {
    renderer_.state() = state;
    renderer_.draw(*framebuffer_, call, front, fs, layout);
    return;
  }
  using pipeline::CullMode;
  const CullMode cull = state.cull;
  if (cull != CullMode::kFront && cull != CullMode::kFrontAndBack) {
    state.cull = CullMode::kBack;
    state.polygon_mode = *polygon_mode(polygon.front_mode);
    renderer_.state() = state;
    renderer_.draw(*framebuffer_, call, front, fs, layout);
  }
  if (cull != CullMode::kBack && cull != CullMode::kFrontAndBack) {
    state.cull = CullMode::kFront;
    state.polygon_mode = *polygon_mode(polygon.back_mode);
    renderer_.state() = state;
    renderer_.draw(*framebuffer_, call, back != nullptr ? *back : front, fs, layout);
  }
}

void Context::clear(GLbitfield mask) {
  if (framebuffer_ == nullptr) return;
  renderer_.state() = render_state();
  pipeline::ClearValues values;
  if (mask & GL_COLOR_BUFFER_BIT) values.color = glm::clamp(color_buffer.clear_color, 0.0f, 1.0f);
  if ((mask & GL_DEPTH_BUFFER_BIT) && config_.depth_bits > 0)
    values.depth = static_cast<float>(std::clamp(depth.clear, 0.0, 1.0));
  if ((mask & GL_STENCIL_BUFFER_BIT) && config_.stencil_bits > 0)
    values.stencil = static_cast<std::uint8_t>(stencil.clear & 0xFF);
  renderer_.clear(*framebuffer_, values);
}

}  // namespace facet::gl
