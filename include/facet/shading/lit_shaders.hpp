// The built-in lit shaders, as vertex and fragment shaders for the pipeline:
//
//   - Gouraud: lighting per vertex (lighting.hpp), the colours interpolated;
//   - flat: the same with the colours taken from each triangle's provoking vertex (for a face
//     normal instead, give each face its own vertices: geom::with_vertex_normals with a crease
//     angle of 0);
//   - Phong: the eye-space position and normal interpolated, the normal renormalized and the
//     lighting evaluated per fragment.
//
// Two-sided lighting lights back faces with the back material and the reversed normal; without
// it back faces are lit like front ones. With fog, each fragment's lit colour is fogged at its
// interpolated eye depth (fog.hpp).
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "facet/geom/mesh.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/shading/fog.hpp"
#include "facet/shading/lighting.hpp"
#include "facet/shading/projector.hpp"
#include "facet/shading/shadow_map.hpp"

namespace facet::shading {

enum class ShadingMode { kFlat, kGouraud, kPhong };

struct LitVertex {
  glm::vec3 position;  // object coordinates
  glm::vec3 normal;
};

// Shadows from one of the lights: that light's terms are scaled by each fragment's visibility in
// the map (Phong: in the per-fragment lighting; Gouraud and flat: FilteredGouraudVertexShader).
struct ShadowReceiver {
  const ShadowMap* map = nullptr;
  int light = 0;              // index into LitUniforms::lights
  glm::mat4 eye_to_world{1};  // the inverse of the camera's view
};

// A slide projector (projector.hpp) on one of the lights: that light's terms are scaled by the
// slide's colour at each fragment, as a shadow's visibility scales them.
struct ProjectorReceiver {
  const Projector* projector = nullptr;
  int light = 0;              // index into LitUniforms::lights: a positional light
  glm::mat4 eye_to_world{1};  // the inverse of the camera's view
};

struct LitUniforms {
  glm::mat4 modelview{1};
  glm::mat4 projection{1};
  glm::mat3 normal_matrix{1};  // xform::normal_matrix(modelview)
  LightingModel model;
  std::vector<Light> lights;  // in eye coordinates (to_eye)
  Material front, back;
  bool two_sided = false;
  std::optional<Fog> fog;
  std::optional<ShadowReceiver> shadow;
  std::optional<ProjectorReceiver> projector;
};

// The uniforms with the lighting prepared for each side (prepare_lighting), what the shaders
// read.
struct LitProgram {
  explicit LitProgram(const LitUniforms& u);
  LitUniforms uniforms;
  SurfaceLighting front, back;
  // A light whose share is scaled per fragment (by a shadow's visibility, a slide's colour or
  // both): its terms alone, without emission or global ambient, for each side.
  struct FilteredLight {
    int light;
    SurfaceLighting front, back;
    glm::mat4 eye_to_slide{1};  // with a projector on it: eye → slide coordinates
  };
  // With a shadow or a projector: the lighting without their lights, and those lights (one or
  // two) apart.
  SurfaceLighting front_rest, back_rest;
  std::vector<FilteredLight> filtered;
};

// The fragment's colour fogged at eye depth `z` when the uniforms ask for fog.
inline glm::vec4 fogged(const LitUniforms& u, glm::vec4 color, float z) noexcept {
  return u.fog ? apply_fog(*u.fog, color, z) : color;
}

inline glm::vec4 lit_color(const SurfaceLighting& s, glm::vec3 p, glm::vec3 n) noexcept {
  const simd::Vec3<float> c = lit_color<float>(s, {p.x, p.y, p.z}, {n.x, n.y, n.z});
  return {c.x, c.y, c.z, s.alpha};
}

// Per-vertex lighting: the front colour in varyings 0–3, the back colour in 4–7 and the eye
// depth in 8.
struct GouraudVertexShader {
  const LitProgram* program;
  pipeline::ShadedVertex<9> operator()(const LitVertex& v) const noexcept {
    const LitUniforms& u = program->uniforms;
    const glm::vec4 eye = u.modelview * glm::vec4(v.position, 1);
    const glm::vec3 p = glm::vec3(eye) / eye.w;
    const glm::vec3 n = glm::normalize(u.normal_matrix * v.normal);
    const glm::vec4 front = lit_color(program->front, p, n);
    const glm::vec4 back = u.two_sided ? lit_color(program->back, p, -n) : front;
    pipeline::ShadedVertex<9> out;
    out.position = u.projection * eye;
    out.varyings = {front.r, front.g, front.b, front.a, back.r, back.g, back.b, back.a, -p.z};
    return out;
  }
};

struct GouraudFragmentShader {
  const LitProgram* program;
  bool operator()(const pipeline::Fragment<9>& f, glm::vec4& color) const noexcept {
    const std::size_t o = f.front_facing ? 0 : 4;
    color = fogged(program->uniforms,
                   {f.varyings[o], f.varyings[o + 1], f.varyings[o + 2], f.varyings[o + 3]},
                   std::abs(f.varyings[8]));
    return true;
  }
};

// The scale of filtered light k (LitProgram::filtered) at eye point p: its visibility in the
// shadow map times the slide's colour, with p's screen derivatives for the slide's mipmaps.
glm::vec3 light_filter(const LitProgram& program, std::size_t k, glm::vec3 p, glm::vec3 dpdx,
                       glm::vec3 dpdy) noexcept;

// Gouraud (and flat) under shadows or a projector (LitProgram::filtered not empty), GL's
// two-pass shadows in one: per vertex the lighting without the filtered lights (front 0–3,
// back 4–7, clamped), the eye depth (8), the eye position (9–11) and each filtered light's terms
// alone (front RGB then back RGB, clamped: 12–17 and 18–23); per fragment each light's terms
// scaled by light_filter at the interpolated position, added, and the sum clamped.
inline constexpr int kFilteredGouraudVaryings = 24;

struct FilteredGouraudVertexShader {
  const LitProgram* program;
  pipeline::ShadedVertex<kFilteredGouraudVaryings> operator()(const LitVertex& v) const noexcept;
};

// The unfogged colour from those varyings and their derivatives.
glm::vec4 filtered_gouraud_color(const LitProgram& program, const float* varyings, const float* ddx,
                                 const float* ddy, bool front_facing) noexcept;

// Derivatives on; the colours and light terms flat for kFlat.
pipeline::VaryingLayout<kFilteredGouraudVaryings> filtered_gouraud_layout(ShadingMode mode);

struct FilteredGouraudFragmentShader {
  const LitProgram* program;
  bool operator()(const pipeline::Fragment<kFilteredGouraudVaryings>& f,
                  glm::vec4& color) const noexcept {
    color = fogged(program->uniforms,
                   filtered_gouraud_color(*program, f.varyings.data(), f.ddx.data(), f.ddy.data(),
                                          f.front_facing),
                   std::abs(f.varyings[8]));
    return true;
  }
};

// Per-fragment lighting: the eye-space position in varyings 0–2, the normal in 3–5.
struct PhongVertexShader {
  const LitProgram* program;
  pipeline::ShadedVertex<6> operator()(const LitVertex& v) const noexcept {
    const LitUniforms& u = program->uniforms;
    const glm::vec4 eye = u.modelview * glm::vec4(v.position, 1);
    const glm::vec3 p = glm::vec3(eye) / eye.w;
    const glm::vec3 n = u.normal_matrix * v.normal;
    pipeline::ShadedVertex<6> out;
    out.position = u.projection * eye;
    out.varyings = {p.x, p.y, p.z, n.x, n.y, n.z};
    return out;
  }
};

// Per-fragment lighting of a batch of up to pipeline::kFragmentBatch fragments whose varyings
// 0–2 are the eye position and 3–5 the normal, in SIMD lanes, unfogged (N = 6 or 8).
template <int N>
void phong_batch(const LitProgram& program, const pipeline::Fragment<N>* f, int count,
                 glm::vec4* colors) noexcept;
extern template void phong_batch<6>(const LitProgram&, const pipeline::Fragment<6>*, int,
                                    glm::vec4*) noexcept;
extern template void phong_batch<8>(const LitProgram&, const pipeline::Fragment<8>*, int,
                                    glm::vec4*) noexcept;

// Lights batches of fragments in SIMD lanes (pipeline::BatchFragmentShader), eight at a time
// where the processor has AVX2 and four otherwise, with the same result either way; a single
// fragment is a batch of one.
struct PhongFragmentShader {
  const LitProgram* program;
  void shade_batch(const pipeline::Fragment<6>* f, int count, glm::vec4* colors) const noexcept;
  bool operator()(const pipeline::Fragment<6>& f, glm::vec4& color) const noexcept {
    shade_batch(&f, 1, &color);
    return true;
  }
};

// The mesh's triangles as lit vertices (normals from the mesh, or averaged from its faces when
// it has none).
std::vector<LitVertex> lit_vertices(const geom::Mesh& mesh, std::vector<std::uint32_t>& indices);

// Draws a lit mesh with the renderer's current state.
void draw_lit(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const geom::Mesh& mesh,
              const LitUniforms& uniforms, ShadingMode mode);
void draw_lit(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const geom::Mesh& mesh,
              const LitProgram& program, ShadingMode mode);

}  // namespace facet::shading

// Compiled in src/shading/fragment_stages*.cpp.
FACET_EXTERN_FRAGMENT_STAGE(9, facet::shading::GouraudFragmentShader);
FACET_EXTERN_FRAGMENT_STAGE(facet::shading::kFilteredGouraudVaryings,
                            facet::shading::FilteredGouraudFragmentShader);
FACET_EXTERN_FRAGMENT_STAGE(6, facet::shading::PhongFragmentShader);
