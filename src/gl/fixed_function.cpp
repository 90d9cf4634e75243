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
#include "facet/pipeline/texture_environment.hpp"
#include "facet/shading/lighting.hpp"

namespace facet::gl {

namespace {

// Unlit vertex processing: the position to clip space by the composite of the projection and
// modelview matrices (one product, as Mesa's fixed-function program does), the current colour
// clamped to [0, 1] (GL_CLAMP_VERTEX_COLOR's default) as varyings 0–3.
// With `secondary`, the vertex's secondary colour (clamped) is written there too.
struct UnlitVertexShader {
  glm::mat4 modelview_projection;

  pipeline::ShadedVertex<4> shade(const FixedVertex& v, glm::vec3* secondary) const noexcept {
    pipeline::ShadedVertex<4> out;
    out.position = modelview_projection * v.position;
    const glm::vec4 c = glm::clamp(v.color, 0.0f, 1.0f);
    out.varyings = {c.r, c.g, c.b, c.a};
    if (secondary != nullptr) *secondary = glm::clamp(glm::vec3(v.secondary_color), 0.0f, 1.0f);
    return out;
  }
  pipeline::ShadedVertex<4> operator()(const FixedVertex& v) const noexcept {
    return shade(v, nullptr);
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
  // GL_SEPARATE_SPECULAR_COLOR: the specular terms go to the secondary colour.
  bool separate_specular = false;

  mutable int cached_material = -1;
  mutable glm::vec4 cached_color{-1};
  mutable shading::SurfaceLighting cached;

  pipeline::ShadedVertex<4> operator()(const FixedVertex& v) const { return shade(v, nullptr); }

  // With `secondary`, the secondary colour is written there: the specular terms with a
  // separate specular colour, else 0 (GL 1.5 §2.14.1).
  pipeline::ShadedVertex<4> shade(const FixedVertex& v, glm::vec3* secondary) const {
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
    simd::Vec3<float> specular{0, 0, 0};
    const simd::Vec3<float> sum =
        shading::light_sum<float>(*lighting, {eye.x, eye.y, eye.z}, {n.x, n.y, n.z},
                                  separate_specular && secondary != nullptr ? &specular : nullptr);
    out.varyings = {std::clamp(sum.x, 0.0f, 1.0f), std::clamp(sum.y, 0.0f, 1.0f),
                    std::clamp(sum.z, 0.0f, 1.0f), std::clamp(alpha, 0.0f, 1.0f)};
    if (secondary != nullptr)
      *secondary = glm::clamp(glm::vec3(specular.x, specular.y, specular.z), 0.0f, 1.0f);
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

// Fog (GL 1.5 §3.10) as Mesa applies it, per fragment on the interpolated fog coordinate c
// (|z| in eye coordinates, or the vertex's glFogCoord): the factor f of the mode (linear
// (end − c)/(end − start), exp e^(−d·c), exp² e^(−(d·c)²)) clamped to [0, 1], the colour
// f·C + (1 − f)·C_fog with its alpha kept.
struct FogParameters {
  GLenum mode = GL_EXP;
  float density = 1, start = 0, end = 1;
  glm::vec3 color{0};

  glm::vec4 apply(const glm::vec4& c, float coord) const noexcept {
    float factor;
    if (mode == GL_LINEAR) {
      factor = end == start ? 1.0f : (end - coord) / (end - start);
    } else if (mode == GL_EXP) {
      factor = std::exp(-density * coord);
    } else {
      const float dc = density * coord;
      factor = std::exp(-dc * dc);
    }
    factor = std::clamp(factor, 0.0f, 1.0f);
    const float k = 1 - factor;
    return {factor * c.r + k * color.r, factor * c.g + k * color.g, factor * c.b + k * color.b,
            c.a};
  }
};

// The alpha test (GL 1.5 §4.1.4): the fragment is discarded when its alpha fails the
// comparison with the reference, both compared as the colour buffer keeps them, as Mesa does
// (rounded to 8 bits for an 8-bit buffer).
struct AlphaTest {
  std::optional<pipeline::CompareFunc> func;  // when on
  float ref = 0;
  bool eight_bits = true;

  bool passes(float alpha) const noexcept {
    if (!func) return true;
    float a = std::clamp(alpha, 0.0f, 1.0f), r = ref;
    if (eight_bits) {
      a = pipeline::round_to_even(a * 255.0f);
      r = pipeline::round_to_even(r * 255.0f);
    }
    using enum pipeline::CompareFunc;
    switch (*func) {
      case kNever:
        return false;
      case kLess:
        return a < r;
      case kEqual:
        return a == r;
      case kLessEqual:
        return a <= r;
      case kGreater:
        return a > r;
      case kNotEqual:
        return a != r;
      case kGreaterEqual:
        return a >= r;
      default:
        return true;
    }
  }
};

// The fragment state past the colour, for untextured draws that have some: fog on varying 4,
// then the alpha test. (Without fog or the alpha test, draws use VaryingColorShader, which runs
// in SIMD lanes.)
template <int N>
struct FixedFragmentShader {
  static_assert(N == 4 || N == 5, "colour, and with fog the fog coordinate");
  FogParameters fog;
  AlphaTest alpha;

  bool operator()(const pipeline::Fragment<N>& f, glm::vec4& out) const noexcept {
    const auto& v = f.varyings;
    out = {v[0], v[1], v[2], v[3]};
    if constexpr (N == 5) out = fog.apply(out, v[4]);
    return alpha.passes(out.a);
  }
};

// A texture unit a draw samples: an enabled unit whose texture is complete, as the pipeline
// samples it, with its environment (GL_COMBINE's, or one of the other functions).
struct ActiveUnit {
  int unit = 0;  // GL's unit number
  pipeline::TextureUnit sampling;
  // A point sprite's unit with GL_COORD_REPLACE: (s, t) run across the point's square, t down
  // from its top (GL_UPPER_LEFT) or up from its bottom.
  bool coord_replace = false, lower_left = false;
  bool combine = false;
  pipeline::TextureCombine combine_state;
};

// The fragment shader of textured draws, and of any with a secondary colour: the primary
// colour (varyings 0–3) through each active unit in turn — its texel from its interpolated
// (s, t, r, q) at varyings 4 + 4k and their derivatives — then the colour sum (the secondary
// colour at `secondary` added, GL 1.5 §3.9), fog (its coordinate at `fog`) and the alpha test.
// The most varyings a fixed-function draw has: the colour, four units' coordinates, the
// secondary colour and the fog coordinate.
constexpr int kMaxTexturedVaryings = 4 + 4 * kMaxTextureUnits + 4 + 1;

template <int N>
struct TexturedFragmentShader {
  std::array<ActiveUnit, kMaxTextureUnits> units{};
  int unit_count = 0;
  int secondary = -1, fog_at = -1;
  FogParameters fog;
  AlphaTest alpha;
  const PolygonStippleGroup* stipple = nullptr;  // the polygon stipple, when it applies

  bool operator()(const pipeline::Fragment<N>& f, glm::vec4& out) const noexcept {
    if (stipple != nullptr &&
        !stipple->passes(static_cast<int>(f.frag_coord.x), static_cast<int>(f.frag_coord.y)))
      return false;
    const auto& v = f.varyings;
    const glm::vec4 primary{v[0], v[1], v[2], v[3]};
    const auto four = [](const std::array<float, N>& a, int at) {
      const auto i = static_cast<std::size_t>(at);
      return glm::vec4(a[i], a[i + 1], a[i + 2], a[i + 3]);
    };
    // Every unit's texel first: GL_COMBINE may read any unit's (the crossbar).
    std::array<glm::vec4, kMaxTextureUnits> texels;
    texels.fill({0, 0, 0, 1});
    for (int k = 0; k < unit_count; ++k) {
      const ActiveUnit& u = units[static_cast<std::size_t>(k)];
      const int at = 4 + 4 * k;
      if (u.coord_replace) {
        // (Constant across the fragment's quad as far as the level of detail goes: the sprite
        // is sampled at its base level.)
        const glm::vec2 pc = f.point_coord;
        const glm::vec4 st{pc.x, u.lower_left ? 1 - pc.y : pc.y, 0, 1};
        texels[static_cast<std::size_t>(u.unit)] =
            pipeline::unit_texel(u.sampling, st, glm::vec4(0), glm::vec4(0));
        continue;
      }
      texels[static_cast<std::size_t>(u.unit)] =
          pipeline::unit_texel(u.sampling, four(v, at), four(f.ddx, at), four(f.ddy, at));
    }
    glm::vec4 c = primary;
    for (int k = 0; k < unit_count; ++k) {
      const ActiveUnit& u = units[static_cast<std::size_t>(k)];
      const glm::vec4& texel = texels[static_cast<std::size_t>(u.unit)];
      if (u.combine) {
        c = pipeline::combine(u.combine_state, {texels, u.unit, u.sampling.env_color, primary, c});
      } else {
        c = pipeline::apply_texture_function(u.sampling.function, pipeline::unit_format(u.sampling),
                                             c, texel, u.sampling.env_color);
      }
    }
    if (secondary >= 0) {
      const auto i = static_cast<std::size_t>(secondary);
      c = {std::min(c.r + v[i], 1.0f), std::min(c.g + v[i + 1], 1.0f),
           std::min(c.b + v[i + 2], 1.0f), c.a};
    }
    if (fog_at >= 0) c = fog.apply(c, v[static_cast<std::size_t>(fog_at)]);
    out = c;
    return alpha.passes(c.a);
  }
};

// The common textured draw — one unit, a 2D texture the lanes sample, GL_MODULATE, GL_DECAL,
// GL_BLEND, GL_REPLACE or GL_ADD, nothing after it (no colour sum, fog, alpha test or stipple) —
// in SIMD lanes: the unit applied to the primary colour, each lane's result the one
// TexturedFragmentShader gives that fragment (LaneTextureUnit's guarantee). Same varyings.
struct OneTextureShader {
  static constexpr unsigned kLaneDerivatives = 0xF0u;  // s, t, r, q (varyings 4–7)
  pipeline::LaneTextureUnit unit;

  bool operator()(const pipeline::Fragment<9>& f, glm::vec4& out) const noexcept {
    const auto& v = f.varyings;
    const auto four = [](const std::array<float, 9>& a, std::size_t i) {
      return glm::vec4(a[i], a[i + 1], a[i + 2], a[i + 3]);
    };
    out = pipeline::apply_texture_unit(unit.unit(), four(v, 0), four(v, 4), four(f.ddx, 4),
                                       four(f.ddy, 4));
    return true;
  }
  template <typename V>
  FACET_LANE_INLINE void shade_lanes(const pipeline::FragmentLanes<9, V>& f,
                                     pipeline::ColorLanes<V>& color) const noexcept {
    const auto& v = f.varyings;
    color = unit.apply<V>({v[0], v[1], v[2], v[3]}, {v[4], v[5], v[6], v[7]},
                          {f.ddx[4], f.ddx[5], f.ddx[6], f.ddx[7]},
                          {f.ddy[4], f.ddy[5], f.ddy[6], f.ddy[7]}, f.live);
  }
};

// One active unit's texture coordinates at a vertex (GL 1.5 §2.11.4): the current ones, or
// those glTexGen generates, times the unit's texture matrix.
struct TexCoordUnit {
  int unit = 0;
  glm::mat4 matrix{1};
  std::array<TexGenState, 4> gen{};
};

// A vertex shader's output with texture coordinates, the secondary colour and the fog
// coordinate after the colour, at the varyings TexturedFragmentShader reads.
template <int N, typename Inner>
struct TexturedVertexShader {
  Inner inner;
  glm::mat4 modelview{1};
  glm::mat3 normal_matrix{1};
  bool normalize = false;
  float rescale = 1;
  std::array<TexCoordUnit, kMaxTextureUnits> units{};
  int unit_count = 0;
  bool needs_eye = false, needs_normal = false;  // some coordinate is generated from them
  int secondary = -1, fog_at = -1;
  bool fog_from_attribute = false;
  // GL 1.4's derived point size (§3.3) at `size_at`: the size scaled by 1/√(a + b·d + c·d²) for
  // the vertex's eye depth d, clamped to the size range.
  int size_at = -1;
  float point_size = 1, size_min = 0, size_max = kMaxPointSize;
  glm::vec3 attenuation{1, 0, 0};

  pipeline::ShadedVertex<N> operator()(const FixedVertex& v) const {
    glm::vec3 second{0};
    const pipeline::ShadedVertex<4> base = inner.shade(v, secondary >= 0 ? &second : nullptr);
    pipeline::ShadedVertex<N> out;
    out.position = base.position;
    out.varyings.fill(0);
    for (std::size_t i = 0; i < 4; ++i) out.varyings[i] = base.varyings[i];
    glm::vec4 eye{0};
    if (needs_eye || (fog_at >= 0 && !fog_from_attribute) || size_at >= 0)
      eye = modelview * v.position;
    glm::vec3 n{0, 0, 1};
    if (needs_normal) {
      n = normal_matrix * v.normal;
      if (normalize) {
        const float length = glm::length(n);
        if (length > 0) n /= length;
      } else if (rescale != 1) {
        n *= rescale;
      }
    }
    for (int k = 0; k < unit_count; ++k) {
      const TexCoordUnit& u = units[static_cast<std::size_t>(k)];
      const glm::vec4 tc = u.matrix * generate(u, v, eye, n);
      for (int i = 0; i < 4; ++i) out.varyings[static_cast<std::size_t>(4 + 4 * k + i)] = tc[i];
    }
    if (secondary >= 0)
      for (int i = 0; i < 3; ++i) out.varyings[static_cast<std::size_t>(secondary + i)] = second[i];
    if (fog_at >= 0)
      out.varyings[static_cast<std::size_t>(fog_at)] =
          fog_from_attribute ? v.fog_coord : std::abs(eye.z);
    if (size_at >= 0) {
      // d as Mesa takes it, the eye-space depth |z|, for the spec's "distance from the eye" (the
      // length of the eye position would size points off the axis smaller than Mesa does).
      const float d = std::abs(eye.z / (eye.w != 0 ? eye.w : 1.0f));
      const float scale = attenuation.x + attenuation.y * d + attenuation.z * d * d;
      const float derived = scale > 0 ? point_size / std::sqrt(scale) : size_max;
      out.varyings[static_cast<std::size_t>(size_at)] =
          std::clamp(std::min(std::max(derived, size_min), size_max), 1.0f, kMaxPointSize);
    }
    return out;
  }

  // The coordinates s, t, r, q of unit `u`: each the current one, or generated by its mode.
  static glm::vec4 generate(const TexCoordUnit& u, const FixedVertex& v, const glm::vec4& eye,
                            const glm::vec3& n) {
    glm::vec4 tc = v.tex_coords[static_cast<std::size_t>(u.unit)];
    // The sphere map's and the reflection map's vectors, from the unit vector to the vertex.
    glm::vec3 r{0};
    float m = 0;
    bool reflected = false;
    for (std::size_t i = 0; i < 4; ++i) {
      const TexGenState& g = u.gen[i];
      if (!g.enabled) continue;
      if ((g.mode == GL_SPHERE_MAP || g.mode == GL_REFLECTION_MAP) && !reflected) {
        glm::vec3 e(eye);
        const float length = glm::length(e);
        if (length > 0) e /= length;
        r = e - 2.0f * glm::dot(n, e) * n;
        m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
        reflected = true;
      }
      switch (g.mode) {
        case GL_OBJECT_LINEAR:
          tc[static_cast<int>(i)] = glm::dot(g.object_plane, v.position);
          break;
        case GL_EYE_LINEAR:
          tc[static_cast<int>(i)] = glm::dot(g.eye_plane, eye);
          break;
        case GL_SPHERE_MAP:
          tc[static_cast<int>(i)] = (m > 0 ? r[static_cast<int>(i)] / m : 0) + 0.5f;
          break;
        case GL_REFLECTION_MAP:
          tc[static_cast<int>(i)] = r[static_cast<int>(i)];
          break;
        case GL_NORMAL_MAP:
          tc[static_cast<int>(i)] = n[static_cast<int>(i)];
          break;
        default:
          break;
      }
    }
    return tc;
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
  s.samples_passed = queries.counter();
  s.viewport = {viewport.x,
                viewport.y,
                viewport.width,
                viewport.height,
                static_cast<float>(viewport.near),
                static_cast<float>(viewport.far)};
  // A zero-sized viewport draws nothing in GL; the pipeline reads zero as "the whole
  // framebuffer", so it gets a rectangle outside every framebuffer instead.
  if (viewport.width == 0 || viewport.height == 0) s.viewport = {-2, -2, 1, 1, 0, 1};
  // Window-space points (glBitmap, glDrawPixels: draw_window_points) are single pixels anywhere
  // on the surface.
  if (window_space_ && target_ != nullptr)
    s.viewport = {0, 0, target_->width(), target_->height(), 0, 1};
  if (scissor.test)
    s.scissor = pipeline::ScissorRect{scissor.x, scissor.y, scissor.width, scissor.height};
  s.cull = polygon.cull ? cull_mode(polygon.cull_face) : pipeline::CullMode::kNone;
  s.front_face = polygon.front_face == GL_CW ? pipeline::FrontFace::kClockwise
                                             : pipeline::FrontFace::kCounterClockwise;
  s.provoking_vertex = pipeline::ProvokingVertex::kLast;
  s.ties = pipeline::TieRule::kBottomLeft;  // as llvmpipe decides them
  s.polygon_mode = *polygon_mode(polygon.front_mode);
  s.polygon_offset = {polygon.offset_factor, polygon.offset_units, polygon.offset_fill,
                      polygon.offset_line, polygon.offset_point};
  s.line_stipple = {line.stipple && !window_space_, line.stipple_factor, line.stipple_pattern};
  // The enabled clip planes, from eye to clip coordinates: (plane · P⁻¹) · clip = plane · eye.
  if (!window_space_) {
    glm::dmat4 inverse_projection{1};
    bool inverted = false;
    for (int i = 0; i < kMaxClipPlanes; ++i) {
      if (!transform.clip_enabled[static_cast<std::size_t>(i)]) continue;
      if (!inverted) {
        inverse_projection = glm::inverse(glm::dmat4(projection()));
        inverted = true;
      }
      const glm::dvec4 p = transform.clip_planes[static_cast<std::size_t>(i)] * inverse_projection;
      s.clip_planes.planes[static_cast<std::size_t>(s.clip_planes.count++)] = {p.x, p.y, p.z, p.w};
    }
  }
  s.line_width = line.width;
  // (Without attenuation the derived size is the size clamped to the range.)
  s.point_size = window_space_
                     ? 1
                     : std::clamp(std::min(std::max(point.size, point.size_min), point.size_max),
                                  1.0f, kMaxPointSize);
  s.point_size_varying = point_size_varying_;
  s.point_sprite = point.sprite && !window_space_;
  s.multisample = multisample.multisample;
  s.line_smooth = line.smooth;
  s.point_smooth = point.smooth && !window_space_;
  // Without a depth buffer the depth test always passes and nothing is written (GL 1.5 §4.1.5);
  // the same for the stencil test (§4.1.5).
  const FramebufferObject::Bits bits = draw_bits();
  s.depth_test = depth.test && bits.depth > 0;
  s.depth_write = depth.write_mask;
  s.depth_func = *compare_func(depth.func);
  s.stencil.enabled = stencil.test && bits.stencil > 0;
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
  if (color_buffer.draw_buffer == GL_NONE) s.color_mask = {false, false, false, false};
  return s;
}

float Context::rescale_factor(const glm::mat3& inverse) const {
  if (!transform.rescale_normal || transform.normalize) return 1;
  const float k = std::sqrt(inverse[0][2] * inverse[0][2] + inverse[1][2] * inverse[1][2] +
                            inverse[2][2] * inverse[2][2]);
  return k > 0 ? 1 / k : 1;
}

namespace {

// The lighting of a draw: the enabled lights (in eye coordinates already), the light model,
// each material's prepared lighting, and the vertex shaders of front and back faces (the back
// one for two-sided lighting: the back material, the normal reversed). It points into itself:
// it stays where it was made.
struct DrawLighting {
  shading::LightingModel model;
  std::vector<shading::Light> lights;
  std::vector<shading::SurfaceLighting> front_prepared, back_prepared;
  LitVertexShader front{}, back{};

  DrawLighting(const Context& c, std::span<const std::array<MaterialState, 2>> materials,
               bool two_sided) {
    const LightingGroup& l = c.lighting;
    model.global_ambient = glm::vec3(l.model_ambient);
    model.local_viewer = l.local_viewer;
    for (const LightState& s : l.lights) {
      if (!s.enabled) continue;
      shading::Light light;
      light.position = s.position;
      light.ambient = glm::vec3(s.ambient);
      light.diffuse = glm::vec3(s.diffuse);
      light.specular = glm::vec3(s.specular);
      light.constant_attenuation = s.constant_attenuation;
      light.linear_attenuation = s.linear_attenuation;
      light.quadratic_attenuation = s.quadratic_attenuation;
      light.spot_direction = s.spot_direction;
      light.spot_cutoff = s.spot_cutoff;
      light.spot_exponent = s.spot_exponent;
      lights.push_back(light);
    }
    LitVertexShader& vs = front;
    vs.modelview_projection = c.projection() * c.modelview();
    vs.modelview = c.modelview();
    const glm::mat3 inverse = glm::inverse(glm::mat3(c.modelview()));
    vs.normal_matrix = glm::transpose(inverse);
    vs.normalize = c.transform.normalize;
    vs.rescale = c.rescale_factor(inverse);
    vs.model = &model;
    vs.separate_specular = l.color_control == GL_SEPARATE_SPECULAR_COLOR;
    vs.lights = lights;
    vs.materials = materials;
    vs.color_material_mode = l.color_material_mode;
    back = front;
    front_prepared.reserve(materials.size());
    for (const auto& m : materials)
      front_prepared.push_back(
          shading::prepare_lighting(model, lights, vs.material_of(m[0], nullptr)));
    front.prepared = &front_prepared;
    front.color_material = l.color_material && l.color_material_face != GL_BACK;
    if (!two_sided) return;
    back.back = true;
    back_prepared.reserve(materials.size());
    for (const auto& m : materials)
      back_prepared.push_back(
          shading::prepare_lighting(model, lights, vs.material_of(m[1], nullptr)));
    back.prepared = &back_prepared;
    back.color_material = l.color_material && l.color_material_face != GL_FRONT;
  }
  DrawLighting(const DrawLighting&) = delete;
  DrawLighting& operator=(const DrawLighting&) = delete;
};

// Window coordinates (x, y, z in [0, 1]) to clip coordinates for a viewport over the whole
// w × h surface and the depth range [0, 1].
glm::mat4 window_to_clip(int w, int h) {
  glm::mat4 m(1);
  m[0][0] = 2.0f / static_cast<float>(w);
  m[1][1] = 2.0f / static_cast<float>(h);
  m[2][2] = 2;
  m[3] = {-1, -1, -1, 1};
  return m;
}

}  // namespace

void Context::draw(pipeline::Primitive primitive, const VertexSource& vertices,
                   std::span<const std::uint32_t> indices) {
  if (vertices.size() == 0) return;
  if (current_program != 0 && render_mode == GL_RENDER && !window_space_)
    return draw_program(primitive, vertices, indices);
  if (render_mode != GL_RENDER && !window_space_) {
    if (!drawing_immediate_) draw_materials_.assign(1, lighting.materials);
    std::vector<FixedVertex> read(vertices.size());
    for (std::size_t i = 0; i < read.size(); ++i) read[i] = vertices(i);
    if (render_mode == GL_SELECT) return select(primitive, read, indices);
    return feedback(primitive, read, indices);
  }
  target_ = draw_framebuffer();
  if (target_ == nullptr) return;
  if (window_space_) {
    const UnlitVertexShader unlit{window_to_clip(target_->width(), target_->height())};
    each_draw_buffer([&] {
      draw_with(primitive, vertices, indices, unlit,
                static_cast<const UnlitVertexShader*>(nullptr));
    });
    return;
  }
  if (!drawing_immediate_) draw_materials_.assign(1, lighting.materials);
  if (lighting.lighting) {
    const DrawLighting lit(*this, draw_materials_, lighting.two_side);
    each_draw_buffer([&] {
      draw_with(primitive, vertices, indices, lit.front, lighting.two_side ? &lit.back : nullptr);
    });
    return;
  }
  const UnlitVertexShader unlit{projection() * modelview()};
  each_draw_buffer([&] {
    draw_with(primitive, vertices, indices, unlit, static_cast<const UnlitVertexShader*>(nullptr));
  });
}

void Context::set_raster_position(const glm::vec4& object) {
  RasterPosition& r = current.raster;
  FixedVertex v = current_vertex();
  v.position = object;
  const glm::vec4 eye = modelview() * object;
  const glm::vec4 clip = projection() * eye;
  // Valid inside the view volume and every enabled clip plane (GL 1.5 §2.13).
  bool inside = std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w &&
                std::abs(clip.z) <= clip.w && clip.w > 0;
  for (int i = 0; i < kMaxClipPlanes; ++i)
    if (transform.clip_enabled[static_cast<std::size_t>(i)] &&
        glm::dot(glm::dvec4(eye), transform.clip_planes[static_cast<std::size_t>(i)]) < 0)
      inside = false;
  r.valid = inside;
  if (!inside) return;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  if (render_mode == GL_SELECT)
    selection.hit((static_cast<float>(viewport.far - viewport.near) * 0.5f * ndc.z +
                   static_cast<float>(viewport.far + viewport.near) * 0.5f));
  const auto n = static_cast<float>(viewport.near), f = static_cast<float>(viewport.far);
  r.window = {
      static_cast<float>(viewport.x) + (ndc.x + 1) * 0.5f * static_cast<float>(viewport.width),
      static_cast<float>(viewport.y) + (ndc.y + 1) * 0.5f * static_cast<float>(viewport.height),
      (f - n) * 0.5f * ndc.z + (n + f) * 0.5f, clip.w};
  glm::vec3 secondary{0};
  if (lighting.lighting) {
    const std::array<std::array<MaterialState, 2>, 1> materials{lighting.materials};
    const DrawLighting lit(*this, materials, false);
    const pipeline::ShadedVertex<4> s = lit.front.shade(v, &secondary);
    r.color = {s.varyings[0], s.varyings[1], s.varyings[2], s.varyings[3]};
  } else {
    r.color = glm::clamp(current.color, 0.0f, 1.0f);
    secondary = glm::clamp(glm::vec3(current.secondary_color), 0.0f, 1.0f);
  }
  r.secondary_color = glm::vec4(secondary, 1);
  // Every unit's coordinates, generated and transformed as a vertex's are.
  const glm::mat3 inverse = glm::inverse(glm::mat3(modelview()));
  glm::vec3 normal = glm::transpose(inverse) * current.normal;
  if (transform.normalize && glm::length(normal) > 0) normal = glm::normalize(normal);
  normal *= rescale_factor(inverse);
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    TexCoordUnit t;
    t.unit = u;
    t.gen = texture.units[static_cast<std::size_t>(u)].gen;
    r.tex_coords[static_cast<std::size_t>(u)] =
        texture_matrix(u) *
        TexturedVertexShader<kMaxTexturedVaryings, UnlitVertexShader>::generate(t, v, eye, normal);
  }
  r.distance = fog.coord_src == GL_FOG_COORD ? current.fog_coord : glm::length(glm::vec3(eye));
}

std::vector<Context::FeedbackShaded> Context::feedback_vertices(
    std::span<const FixedVertex> vertices) {
  std::vector<FeedbackShaded> out(vertices.size());
  TexCoordUnit unit0;
  unit0.matrix = texture_matrix(0);
  unit0.gen = texture.units[0].gen;
  const glm::mat3 inverse = glm::inverse(glm::mat3(modelview()));
  const glm::mat3 normal_matrix = glm::transpose(inverse);
  const float rescale = rescale_factor(inverse);
  std::optional<DrawLighting> lit;
  if (lighting.lighting) lit.emplace(*this, draw_materials_, false);
  const glm::mat4 mvp = projection() * modelview();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const FixedVertex& v = vertices[i];
    FeedbackShaded& o = out[i];
    if (lit) {
      const pipeline::ShadedVertex<4> s = lit->front.shade(v, nullptr);
      o.position = s.position;
      o.color = {s.varyings[0], s.varyings[1], s.varyings[2], s.varyings[3]};
    } else {
      o.position = mvp * v.position;
      o.color = glm::clamp(v.color, 0.0f, 1.0f);
    }
    const glm::vec4 eye = modelview() * v.position;
    glm::vec3 n = normal_matrix * v.normal;
    if (transform.normalize && glm::length(n) > 0) n = glm::normalize(n);
    n *= rescale;
    o.tex_coord =
        unit0.matrix *
        TexturedVertexShader<kMaxTexturedVaryings, UnlitVertexShader>::generate(unit0, v, eye, n);
  }
  return out;
}

void Context::draw_window_points(std::span<const FixedVertex> points) {
  window_space_ = true;
  try {
    draw(pipeline::Primitive::kPoints, points);
  } catch (...) {
    window_space_ = false;
    throw;
  }
  window_space_ = false;
}

namespace {

pipeline::TextureFunction texture_function(GLenum mode) {
  switch (mode) {
    case GL_DECAL:
      return pipeline::TextureFunction::kDecal;
    case GL_BLEND:
      return pipeline::TextureFunction::kBlend;
    case GL_REPLACE:
      return pipeline::TextureFunction::kReplace;
    case GL_ADD:
      return pipeline::TextureFunction::kAdd;
    default:
      return pipeline::TextureFunction::kModulate;
  }
}

pipeline::CombineFunction combine_function(GLenum f) {
  using pipeline::CombineFunction;
  switch (f) {
    case GL_REPLACE:
      return CombineFunction::kReplace;
    case GL_ADD:
      return CombineFunction::kAdd;
    case GL_ADD_SIGNED:
      return CombineFunction::kAddSigned;
    case GL_INTERPOLATE:
      return CombineFunction::kInterpolate;
    case GL_SUBTRACT:
      return CombineFunction::kSubtract;
    case GL_DOT3_RGB:
      return CombineFunction::kDot3Rgb;
    case GL_DOT3_RGBA:
      return CombineFunction::kDot3Rgba;
    default:
      return CombineFunction::kModulate;
  }
}

pipeline::CombineArgument combine_argument(GLenum source, GLenum operand) {
  using pipeline::CombineOperand;
  using pipeline::CombineSourceKind;
  pipeline::CombineArgument a;
  switch (source) {
    case GL_TEXTURE:
      a.source = CombineSourceKind::kTexture;
      break;
    case GL_CONSTANT:
      a.source = CombineSourceKind::kConstant;
      break;
    case GL_PRIMARY_COLOR:
      a.source = CombineSourceKind::kPrimary;
      break;
    case GL_PREVIOUS:
      a.source = CombineSourceKind::kPrevious;
      break;
    default:
      a.source = CombineSourceKind::kTextureUnit;
      a.unit = static_cast<int>(source - GL_TEXTURE0);
      break;
  }
  switch (operand) {
    case GL_ONE_MINUS_SRC_COLOR:
      a.operand = CombineOperand::kOneMinusColor;
      break;
    case GL_SRC_ALPHA:
      a.operand = CombineOperand::kAlpha;
      break;
    case GL_ONE_MINUS_SRC_ALPHA:
      a.operand = CombineOperand::kOneMinusAlpha;
      break;
    default:
      a.operand = CombineOperand::kColor;
      break;
  }
  return a;
}

pipeline::TextureCombine combine_of(const TextureUnitState& u) {
  pipeline::TextureCombine c;
  c.rgb = combine_function(u.combine_rgb);
  c.alpha = combine_function(u.combine_alpha);
  for (std::size_t i = 0; i < 3; ++i) {
    c.rgb_args[i] = combine_argument(u.source_rgb[i], u.operand_rgb[i]);
    c.alpha_args[i] = combine_argument(u.source_alpha[i], u.operand_alpha[i]);
  }
  c.rgb_scale = u.rgb_scale;
  c.alpha_scale = u.alpha_scale;
  return c;
}

// The units a draw samples (GL 1.5 §3.8.15): each unit's highest enabled target (cube map, 3D,
// 2D, 1D), when the texture bound to it is complete; an incomplete one leaves the unit off.
struct DrawUnits {
  std::array<ActiveUnit, kMaxTextureUnits> fragment{};
  std::array<TexCoordUnit, kMaxTextureUnits> vertex{};
  int count = 0;
  bool needs_eye = false, needs_normal = false;
  bool lod_matters = false;  // some unit's samples depend on λ: the draw takes derivatives
};

// In window space (glBitmap, glDrawPixels) the vertices carry the raster position's
// coordinates: no generation, no texture matrix.
DrawUnits draw_units(const Context& c, bool window_space, bool points) {
  DrawUnits d;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnitState& unit = c.texture.units[static_cast<std::size_t>(u)];
    int target = kTextureTargets - 1;
    while (target >= 0 && !unit.enabled[static_cast<std::size_t>(target)]) --target;
    if (target < 0) continue;
    const TextureObject* object = c.textures.find(static_cast<TextureTargetIndex>(target),
                                                  unit.bound[static_cast<std::size_t>(target)]);
    if (object == nullptr) continue;
    const TextureParameters sampling = c.sampling(u, *object);
    if (!object->complete(sampling)) continue;
    ActiveUnit& a = d.fragment[static_cast<std::size_t>(d.count)];
    a.unit = u;
    a.sampling.texture = &object->pipeline_texture();
    a.sampling.sampler = object->sampler(sampling);
    a.sampling.sampler.lod_bias += unit.lod_bias;
    a.sampling.function = texture_function(unit.env_mode);
    a.sampling.env_color = unit.env_color;
    a.sampling.depth_as = object->depth_as();
    d.lod_matters = d.lod_matters || pipeline::lod_matters(a.sampling.sampler);
    a.coord_replace = points && c.point.sprite && unit.coord_replace;
    a.lower_left = c.point.sprite_origin == GL_LOWER_LEFT;
    a.combine = unit.env_mode == GL_COMBINE;
    if (a.combine) a.combine_state = combine_of(unit);
    TexCoordUnit& t = d.vertex[static_cast<std::size_t>(d.count)];
    t.unit = u;
    if (window_space) {
      ++d.count;
      continue;
    }
    t.matrix = c.texture_matrix(u);
    t.gen = unit.gen;
    for (const TexGenState& g : unit.gen) {
      if (!g.enabled) continue;
      d.needs_eye = d.needs_eye || g.mode != GL_OBJECT_LINEAR;
      d.needs_normal = d.needs_normal || g.mode == GL_SPHERE_MAP || g.mode == GL_REFLECTION_MAP ||
                       g.mode == GL_NORMAL_MAP;
    }
    ++d.count;
  }
  return d;
}

}  // namespace

template <typename VertexShader>
void Context::draw_with(pipeline::Primitive primitive, const VertexSource& vertices,
                        std::span<const std::uint32_t> indices, const VertexShader& front,
                        const VertexShader* back) {
  AlphaTest alpha;
  if (color_buffer.alpha_test) alpha.func = compare_func(color_buffer.alpha_func);
  alpha.ref = color_buffer.alpha_ref;
  alpha.eight_bits = target_->color_attachments() == 0 ||
                     target_->color_format(0) == pipeline::ColorFormat::kRgba8;
  FogParameters fog_parameters{fog.mode, fog.density, fog.start, fog.end, glm::vec3(fog.color)};
  // In window space the fog coordinate is the raster position's distance, in the attribute.
  const bool attribute = fog.coord_src == GL_FOG_COORD || window_space_;
  const DrawUnits units =
      draw_units(*this, window_space_, is_point_primitive(primitive) && !window_space_);
  // The colour sum (GL 1.5 §3.9): with GL_COLOR_SUM, or lighting with a separate specular colour.
  const bool secondary =
      fog.color_sum || (lighting.lighting && lighting.color_control == GL_SEPARATE_SPECULAR_COLOR);
  // The polygon stipple masks filled polygons (GL 1.5 §3.5.2).
  const bool stippled = polygon.stipple && !window_space_ && !is_point_primitive(primitive) &&
                        !is_line_primitive(primitive) && polygon.front_mode == GL_FILL &&
                        polygon.back_mode == GL_FILL;
  // Points whose size the distance attenuation derives per vertex (GL 1.5 §3.3): the size a
  // varying after the others.
  const bool points = is_point_primitive(primitive) ||
                      (!is_line_primitive(primitive) &&
                       (polygon.front_mode == GL_POINT || polygon.back_mode == GL_POINT));
  const bool attenuated =
      points && !window_space_ && point.distance_attenuation != glm::vec3(1, 0, 0);
  if (units.count > 0 || secondary || stippled || attenuated) {
    const int base = 4 + 4 * units.count + (secondary ? 4 : 0) + (fog.enabled ? 1 : 0);
    const int needed = base + (attenuated ? 1 : 0);
    const auto textured = [&]<int N>() {
      TexturedFragmentShader<N> fs;
      fs.units = units.fragment;
      fs.unit_count = units.count;
      fs.secondary = secondary ? 4 + 4 * units.count : -1;
      fs.fog_at = fog.enabled ? 4 + 4 * units.count + (secondary ? 4 : 0) : -1;
      fs.fog = fog_parameters;
      fs.alpha = alpha;
      if (stippled) fs.stipple = &polygon_stipple;
      const auto wrap = [&](const VertexShader& inner) {
        TexturedVertexShader<N, VertexShader> vs{inner};
        vs.modelview = modelview();
        const glm::mat3 inverse = glm::inverse(glm::mat3(modelview()));
        vs.normal_matrix = glm::transpose(inverse);
        vs.normalize = transform.normalize;
        vs.rescale = rescale_factor(inverse);
        vs.units = units.vertex;
        vs.unit_count = units.count;
        vs.needs_eye = units.needs_eye;
        vs.needs_normal = units.needs_normal;
        vs.secondary = fs.secondary;
        vs.fog_at = fs.fog_at;
        vs.fog_from_attribute = attribute;
        if (attenuated) {
          vs.size_at = base;
          vs.point_size = point.size;
          vs.size_min = point.size_min;
          vs.size_max = point.size_max;
          vs.attenuation = point.distance_attenuation;
        }
        return vs;
      };
      const TexturedVertexShader<N, VertexShader> textured_front = wrap(front);
      point_size_varying_ = attenuated ? base : -1;
      struct Reset {
        int& v;
        ~Reset() { v = -1; }
      } reset{point_size_varying_};
      std::optional<TexturedVertexShader<N, VertexShader>> textured_back;
      if (back != nullptr) textured_back = wrap(*back);
      if constexpr (N == 9) {
        const ActiveUnit& only = units.fragment[0];
        const bool lanes =
            units.count == 1 && !only.combine && !only.coord_replace && !secondary &&
            !fog.enabled && !alpha.func && !stippled && !only.sampling.depth_as &&
            pipeline::LaneSampler::accepts(*only.sampling.texture, only.sampling.sampler);
        if (lanes)
          return draw_faces(primitive, vertices, indices, textured_front,
                            textured_back ? &*textured_back : nullptr,
                            OneTextureShader{pipeline::LaneTextureUnit(only.sampling)},
                            pipeline::lod_matters(only.sampling.sampler), -1);
      }
      draw_faces(primitive, vertices, indices, textured_front,
                 textured_back ? &*textured_back : nullptr, fs, units.lod_matters, fs.secondary);
    };
    if (needed <= 9) return textured.template operator()<9>();
    if (needed <= 13) return textured.template operator()<13>();
    return textured.template operator()<kMaxTexturedVaryings>();
  }
  if (!fog.enabled) {
    if (!alpha.func)
      return draw_faces(primitive, vertices, indices, front, back,
                        pipeline::VaryingColorShader<4>{});
    return draw_faces(primitive, vertices, indices, front, back, FixedFragmentShader<4>{{}, alpha});
  }
  const FogCoordinate<VertexShader> fogged_front{front, modelview(), attribute};
  std::optional<FogCoordinate<VertexShader>> fogged_back;
  if (back != nullptr) fogged_back = FogCoordinate<VertexShader>{*back, modelview(), attribute};
  draw_faces(primitive, vertices, indices, fogged_front, fogged_back ? &*fogged_back : nullptr,
             FixedFragmentShader<5>{fog_parameters, alpha});
}

template <typename VertexShader, typename FragmentShader>
void Context::draw_faces(pipeline::Primitive primitive, const VertexSource& vertices,
                         std::span<const std::uint32_t> indices, const VertexShader& front,
                         const VertexShader* back, const FragmentShader& fs, bool derivatives,
                         int secondary_at) {
  constexpr int N =
      VaryingCount<std::remove_cvref_t<decltype(front(std::declval<const FixedVertex&>()))>>::value;
  pipeline::RenderState state = render_state();
  pipeline::VaryingLayout<N> layout;
  // Flat shading takes the colour from the provoking vertex; the fog coordinate is interpolated.
  // So does the secondary colour; texture coordinates are interpolated, with their derivatives
  // for the level of detail.
  if (lighting.shade_model == GL_FLAT) {
    for (int i = 0; i < 4; ++i)
      layout.modes[static_cast<std::size_t>(i)] = pipeline::Interpolation::kFlat;
    if (secondary_at >= 0)
      for (int i = secondary_at; i < secondary_at + 4 && i < N; ++i)
        layout.modes[static_cast<std::size_t>(i)] = pipeline::Interpolation::kFlat;
  }
  layout.derivatives = derivatives;
  // The vertices' edge flags, where a face is drawn as lines or points and some edge is off.
  thread_local std::vector<std::uint8_t> edge_flags;
  std::span<const std::uint8_t> flags;
  if ((polygon.front_mode != GL_FILL || polygon.back_mode != GL_FILL) &&
      vertices.edge_flags(edge_flags))
    flags = edge_flags;
  const auto draw = [&](const VertexShader& vs) {
    renderer_.state() = state;
    renderer_.draw_stages<N>(*target_, pipeline::VertexStage<N>::of(vertices, vs), vertices.size(),
                             indices, primitive, std::nullopt, 1,
                             pipeline::FragmentStage<N>::of(fs), layout, flags);
  };
  // Front and back faces differ where two-sided lighting shades them apart (`back`) or their
  // polygon modes differ (the pipeline has one for both): then the front faces are drawn in one
  // pass and the back faces in another, each culling the other faces.
  const bool polygons = !is_point_primitive(primitive) && !is_line_primitive(primitive);
  if (!polygons || (back == nullptr && polygon.front_mode == polygon.back_mode)) return draw(front);
  using pipeline::CullMode;
  const CullMode cull = state.cull;
  if (cull != CullMode::kFront && cull != CullMode::kFrontAndBack) {
    state.cull = CullMode::kBack;
    state.polygon_mode = *polygon_mode(polygon.front_mode);
    draw(front);
  }
  if (cull != CullMode::kBack && cull != CullMode::kFrontAndBack) {
    state.cull = CullMode::kFront;
    state.polygon_mode = *polygon_mode(polygon.back_mode);
    draw(back != nullptr ? *back : front);
  }
}

void Context::clear(GLbitfield mask) {
  // Outside GL_RENDER mode nothing is drawn, clears included (as Mesa has it).
  if (render_mode != GL_RENDER) return;
  pipeline::ClearValues values;
  const FramebufferObject::Bits bits = draw_bits();
  if (mask & GL_COLOR_BUFFER_BIT) values.color = glm::clamp(color_buffer.clear_color, 0.0f, 1.0f);
  if ((mask & GL_DEPTH_BUFFER_BIT) && bits.depth > 0)
    values.depth = static_cast<float>(std::clamp(depth.clear, 0.0, 1.0));
  if ((mask & GL_STENCIL_BUFFER_BIT) && bits.stencil > 0)
    values.stencil = static_cast<std::uint8_t>(stencil.clear & 0xFF);
  if (!clear_with(values)) return;
  if ((mask & GL_ACCUM_BUFFER_BIT) && accum_buffer_ != nullptr && !draws_to_object()) {
    std::optional<pipeline::ScissorRect> rect;
    if (scissor.test)
      rect = pipeline::ScissorRect{scissor.x, scissor.y, scissor.width, scissor.height};
    accum_buffer_->clear(glm::dvec4(glm::clamp(accum.clear, -1.0f, 1.0f)), rect);
  }
}

void Context::clear_buffer(int draw_buffer, std::optional<glm::vec4> color,
                           std::optional<float> depth_value,
                           std::optional<std::uint8_t> stencil_value) {
  if (render_mode != GL_RENDER) return;
  pipeline::ClearValues values;
  const FramebufferObject::Bits bits = draw_bits();
  // The default framebuffer's one draw buffer; a framebuffer object's draw buffer k is its draw
  // target's attachment k.
  const bool drawn = draws_to_object() || (draw_buffer == 0 && color_buffer.draw_buffer != GL_NONE);
  if (color && drawn) {
    values.color = color;
    values.attachment = draws_to_object() ? draw_buffer : -1;
  }
  if (depth_value && bits.depth > 0) values.depth = std::clamp(*depth_value, 0.0f, 1.0f);
  if (stencil_value && bits.stencil > 0) values.stencil = stencil_value;
  clear_with(values);
}

bool Context::clear_with(const pipeline::ClearValues& values) {
  pipeline::Framebuffer* const fb = draw_framebuffer();
  if (fb == nullptr) return false;
  renderer_.state() = render_state();
  each_draw_buffer([&] { renderer_.clear(*fb, values); });
  return true;
}

}  // namespace facet::gl
