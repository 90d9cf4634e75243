// Bump mapping and normal mapping: the Phong shader's normal perturbed per fragment so that a
// smooth surface shades as if rough, without moving its geometry.
//
// Bump mapping (Blinn): for the surface displaced by d(s, t) along its unit normal n̂,
// p' = p + d·n̂, the normal becomes (dropping the d·n̂ᵤ terms, small where |d| ≪ 1)
//
//   n' = p'ᵤ × p'ᵥ ≈ n + (∂d/∂s)(n̂ × pᵥ) − (∂d/∂t)(n̂ × pᵤ),    n = pᵤ × pᵥ
//
// with ∂d/∂s, ∂d/∂t central differences of a height texture (scaled). The texts print the last
// term with a plus sign; (∂d/∂t)(pᵤ × n̂) is what the cross product gives.
//
// Normal mapping: the texel is a unit normal in the surface's tangent frame (T along pᵤ made
// perpendicular to n̂, B = n̂ × T turned to pᵥ's side, n̂), stored as (n + 1)/2 in RGB;
// normal_map_from_height makes one from a height texture with the same convention, so that both
// methods shade alike a surface whose (s, t) run one unit per unit of length (a normal map's
// frame is unit whatever the parameterization; Blinn's formula scales with |pᵤ × pᵥ|).
#pragma once

#include <memory>

#include "facet/geom/mesh.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"
#include "facet/shading/lit_shaders.hpp"
#include "facet/shading/textured_shaders.hpp"

namespace facet::shading {

enum class BumpMethod { kHeight, kNormalMap };

struct BumpMap {
  std::shared_ptr<const pipeline::Texture> texture;  // a height map (red) or a normal map
  pipeline::Sampler sampler;
  BumpMethod method = BumpMethod::kHeight;
  float scale = 0.05f;  // heights: d = scale · texel red, in the surface's (s, t) units
};

// Blinn's perturbed normal (unnormalized) for unit normal n, parametric derivatives pu, pv and
// height derivatives du = ∂d/∂s, dv = ∂d/∂t.
glm::vec3 blinn_normal(glm::vec3 n, glm::vec3 pu, glm::vec3 pv, float du, float dv) noexcept;

// ∂d/∂s and ∂d/∂t at (s, t): central differences a texel apart on the height map's base level.
glm::vec2 height_gradient(const BumpMap& bump, glm::vec2 st) noexcept;

// A tangent-space normal map (RGB8) of a height texture: n = normalize(−scale·∂h/∂s,
// −scale·∂h/∂t, 1) by central differences, wrapping around the edges.
pipeline::Texture normal_map_from_height(const pipeline::Texture& height, float scale);

struct BumpVertex {
  glm::vec3 position, normal;
  glm::vec2 texcoord;
  glm::vec3 pu, pv;
};

// Phong's varyings (eye position 0–2, normal 3–5), then s, t (6, 7), then pᵤ (8–10) and pᵥ
// (11–13) in eye coordinates.
struct BumpVertexShader {
  const LitProgram* program;
  pipeline::ShadedVertex<14> operator()(const BumpVertex& v) const noexcept;
};

// The bumped lighting, then the texture units (textured_shaders.hpp) with the same (s, t), then
// fog.
struct BumpFragmentShader {
  const LitProgram* program;
  const BumpMap* bump;
  std::span<const pipeline::TextureUnit> units;
  void shade_batch(const pipeline::Fragment<14>* f, int count, glm::vec4* colors) const noexcept;
  bool operator()(const pipeline::Fragment<14>& f, glm::vec4& color) const noexcept {
    shade_batch(&f, 1, &color);
    return true;
  }
};

// Draws a textured mesh Phong-lit with its normals bumped, and coloured by `units` after the
// lighting. Throws kInvalidArgument for a mesh without texture coordinates, a bump map without a
// texture or a unit without one.
void draw_bump_mapped(pipeline::Renderer& renderer, pipeline::Framebuffer& fb,
                      const geom::Mesh& mesh, const LitProgram& program, const BumpMap& bump,
                      std::span<const pipeline::TextureUnit> units = {});

}  // namespace facet::shading

// Compiled in src/shading/fragment_stages*.cpp.
FACET_EXTERN_FRAGMENT_STAGE(14, facet::shading::BumpFragmentShader);
