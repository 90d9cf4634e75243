// Environment mapping: a surface that mirrors (or refracts) its surroundings, looked up from a
// picture of them taken from the object's centre — a cube map (six 90° views, the largest
// component of the direction picking the face, pipeline/cube_map.hpp) or a sphere map (GL's
// SPHERE_MAP coordinates of the eye-space direction).
//
//   reflection   R = 2(N·V)N − V                 (V towards the eye, both unit)
//   refraction   T = refract(−V, N, η)           (GLSL's; η = n₁/n₂, total internal
//                                                 reflection falls back to R)
//   Fresnel      F = F₀ + (1 − F₀)(1 − N·V)⁵     (Schlick; F₀ = ((1 − η)/(1 + η))²)
//
// The Phong shader's lit colour is mixed with the environment's: (1 − k)·lit + k·env(R) for a
// mirror of reflectivity k; a refracting surface shows F·env(R) + (1 − F)·env(T) blended in the
// same proportion.
#pragma once

#include <memory>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "facet/geom/mesh.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"
#include "facet/shading/lit_shaders.hpp"

namespace facet::shading {

// The texts' R = 2(N·V)N − V for unit N and V (V from the surface towards the eye).
inline glm::vec3 reflection_direction(glm::vec3 n, glm::vec3 v) noexcept {
  return 2 * glm::dot(n, v) * n - v;
}

// GL's sphere-map coordinates of an eye-space reflection direction r:
// m = 2·√(rx² + ry² + (rz + 1)²), s = rx/m + ½, t = ry/m + ½.
glm::vec2 sphere_map_coordinates(glm::vec3 r) noexcept;

// The eye-space reflection direction whose sphere-map coordinates are (s, t): the mirror ball's
// normal n = (2s − 1, 2t − 1, √(1 − x² − y²)) reflecting the view (0, 0, 1), r = 2·n_z·n − (0, 0,
// 1); points beyond the ball's rim are taken at the rim.
glm::vec3 sphere_map_direction(glm::vec2 st) noexcept;

// A sphere map (size × size, RGBA32F, mipmapped) of the surroundings a cube map holds, seen by a
// camera whose eye-to-world rotation is `eye_to_world`: GL's SPHERE_MAP texture is the mirror
// ball photographed along the view, so it is made again when the camera turns. Throws
// kInvalidArgument for a size outside [4, 4096] or a texture that is not a cube map.
pipeline::Texture sphere_map_from_cube(const pipeline::Texture& cube, const glm::mat3& eye_to_world,
                                       int size);

// A cube map whose texel in each direction holds that direction normalized, (d + 1)/2 in RGB
// (the texts' normalization cube map: a lookup instead of a square root per fragment).
pipeline::Texture normalization_cube_map(int size);

struct Environment {
  std::shared_ptr<const pipeline::Texture> cube;  // a cube map in world directions
  // A 2D sphere map in eye directions (GL's SPHERE_MAP), looked up instead of the cube when set.
  std::shared_ptr<const pipeline::Texture> sphere;
  pipeline::Sampler sampler;
  float reflectivity = 1;      // k: how much of the colour the environment gives
  float refraction_ratio = 0;  // η = n₁/n₂; 0: a mirror, no refraction
  glm::mat3 eye_to_world{1};   // the camera's inverse rotation
};

// A lit colour with the environment seen in direction r and (when refracting) t, both in eye
// coordinates, for unit normal n and view v.
glm::vec4 environment_color(const Environment& e, glm::vec4 lit, glm::vec3 n, glm::vec3 v,
                            glm::vec3 dndx, glm::vec3 dndy) noexcept;

// Per-fragment lighting (PhongVertexShader's varyings) mixed with the environment.
struct EnvironmentPhongFragmentShader {
  const LitProgram* program;
  const Environment* environment;
  void shade_batch(const pipeline::Fragment<6>* f, int count, glm::vec4* colors) const noexcept;
  bool operator()(const pipeline::Fragment<6>& f, glm::vec4& color) const noexcept {
    shade_batch(&f, 1, &color);
    return true;
  }
};

// Draws a mesh Phong-lit and environment-mapped with the renderer's current state.
void draw_environment_mapped(pipeline::Renderer& renderer, pipeline::Framebuffer& fb,
                             const geom::Mesh& mesh, const LitProgram& program,
                             const Environment& environment);

}  // namespace facet::shading

// Compiled in src/shading/fragment_stages*.cpp.
FACET_EXTERN_FRAGMENT_STAGE(6, facet::shading::EnvironmentPhongFragmentShader);
