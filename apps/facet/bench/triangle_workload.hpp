// The workload of `facet bench triangles` and of the OSMesa peer program, so both draw exactly
// the same: N right-isosceles triangles with legs of `leg` pixels along +x and +y, at uniformly
// random window positions and depths, with random per-vertex colours, from a fixed seed.
//
// Lit (Phong) runs give every vertex a random normal facing the viewer and light the triangles,
// in eye coordinates equal to window ones (an identity model-view under the orthographic
// projection), with `lights` white point lights hung above the frame and a shiny material.
#pragma once

#include <cstdint>
#include <vector>

#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"
#include "facet/shading/light.hpp"
#include "facet/shading/material.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::bench {

struct TriangleVertex {
  glm::vec3 position;  // window x, y in pixels; z in [−1, 1] (an orthographic depth)
  glm::vec4 color;
};

struct TriangleWorkload {
  int count = 100000;
  double leg = 10;
  int width = 1920, height = 1080;
  std::uint32_t seed = 1;
};

// 3·count vertices, a triangle per three, counter-clockwise.
std::vector<TriangleVertex> make_triangles(const TriangleWorkload& w);

// One unit normal per vertex of make_triangles, within 60° of +z.
std::vector<glm::vec3> make_normals(const TriangleWorkload& w);

// `count` (1 to 8) point lights with slight attenuation, spread over the frame at a height of
// half its width, and the material they light.
std::vector<shading::Light> bench_lights(const TriangleWorkload& w, int count);
shading::Material bench_material();

// Textured runs: a 256×256 RGBA8 texture of seeded random texels with its mipmaps, and texture
// coordinates s = x·1.5/256, t = y·1.5/256 from each vertex's window position, so that a pixel
// spans 1.5 texels (λ ≈ 0.58: trilinear filtering blends levels 0 and 1). The texture modulates
// the vertex colour.
inline constexpr int kBenchTextureSize = 256;
inline constexpr float kBenchTexelsPerPixel = 1.5f;
pipeline::Texture bench_texture();
// One (s, t) per vertex of make_triangles.
std::vector<glm::vec2> make_texcoords(const std::vector<TriangleVertex>& vertices);

}  // namespace facet::bench
