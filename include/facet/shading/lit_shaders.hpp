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

namespace facet::shading {

enum class ShadingMode { kFlat, kGouraud, kPhong };

struct LitVertex {
  glm::vec3 position;  // object coordinates
  glm::vec3 normal;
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
};

// The fragment's colour fogged at eye depth `z` when the uniforms ask for fog.
inline glm::vec4 fogged(const LitUniforms& u, glm::vec4 color, float z) noexcept {
  return u.fog ? apply_fog(*u.fog, color, z) : color;
}

// Per-vertex lighting: the front colour in varyings 0–3, the back colour in 4–7 and the eye
// depth in 8.
struct GouraudVertexShader {
  const LitUniforms* u;
  pipeline::ShadedVertex<9> operator()(const LitVertex& v) const noexcept {
    const glm::vec4 eye = u->modelview * glm::vec4(v.position, 1);
    const glm::vec3 p = glm::vec3(eye) / eye.w;
    const glm::vec3 n = glm::normalize(u->normal_matrix * v.normal);
    const glm::vec4 front = illuminate(u->model, u->lights, u->front, p, n);
    const glm::vec4 back = u->two_sided ? illuminate(u->model, u->lights, u->back, p, -n) : front;
    pipeline::ShadedVertex<9> out;
    out.position = u->projection * eye;
    out.varyings = {front.r, front.g, front.b, front.a, back.r, back.g, back.b, back.a, -p.z};
    return out;
  }
};

struct GouraudFragmentShader {
  const LitUniforms* u;
  bool operator()(const pipeline::Fragment<9>& f, glm::vec4& color) const noexcept {
    const std::size_t o = f.front_facing ? 0 : 4;
    color = fogged(*u, {f.varyings[o], f.varyings[o + 1], f.varyings[o + 2], f.varyings[o + 3]},
                   std::abs(f.varyings[8]));
    return true;
  }
};

// Per-fragment lighting: the eye-space position in varyings 0–2, the normal in 3–5.
struct PhongVertexShader {
  const LitUniforms* u;
  pipeline::ShadedVertex<6> operator()(const LitVertex& v) const noexcept {
    const glm::vec4 eye = u->modelview * glm::vec4(v.position, 1);
    const glm::vec3 p = glm::vec3(eye) / eye.w;
    const glm::vec3 n = u->normal_matrix * v.normal;
    pipeline::ShadedVertex<6> out;
    out.position = u->projection * eye;
    out.varyings = {p.x, p.y, p.z, n.x, n.y, n.z};
    return out;
  }
};

struct PhongFragmentShader {
  const LitUniforms* u;
  bool operator()(const pipeline::Fragment<6>& f, glm::vec4& color) const noexcept {
    const glm::vec3 p{f.varyings[0], f.varyings[1], f.varyings[2]};
    glm::vec3 n{f.varyings[3], f.varyings[4], f.varyings[5]};
    const float length = glm::length(n);
    n = length > 0 ? n / length : glm::vec3(0, 0, 1);
    const bool back = u->two_sided && !f.front_facing;
    color = fogged(*u, illuminate(u->model, u->lights, back ? u->back : u->front, p, back ? -n : n),
                   std::abs(p.z));
    return true;
  }
};

// The mesh's triangles as lit vertices (normals from the mesh, or averaged from its faces when
// it has none).
std::vector<LitVertex> lit_vertices(const geom::Mesh& mesh, std::vector<std::uint32_t>& indices);

// Draws a lit mesh with the renderer's current state.
void draw_lit(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const geom::Mesh& mesh,
              const LitUniforms& uniforms, ShadingMode mode);

}  // namespace facet::shading
