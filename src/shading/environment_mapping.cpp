// Reflection and refraction of an environment map.
#include "facet/shading/environment_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/pipeline/cube_map.hpp"

namespace facet::shading {

glm::vec2 sphere_map_coordinates(glm::vec3 r) noexcept {
  const float m = 2 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
  if (m == 0) return {0.5f, 0.5f};  // straight back at the eye: the map's rim
  return {r.x / m + 0.5f, r.y / m + 0.5f};
}

glm::vec3 sphere_map_direction(glm::vec2 st) noexcept {
  glm::vec2 xy = 2.0f * st - 1.0f;
  const float r2 = glm::dot(xy, xy);
  if (r2 > 1) xy /= std::sqrt(r2);
  const float z = std::sqrt(std::max(1 - glm::dot(xy, xy), 0.0f));
  return {2 * z * xy.x, 2 * z * xy.y, 2 * z * z - 1};
}

pipeline::Texture sphere_map_from_cube(const pipeline::Texture& cube, const glm::mat3& eye_to_world,
                                       int size) {
  if (size < 4 || size > 4096)
    throw_invalid_argument("sphere map size", size, "must be in [4, 4096]");
  if (cube.target() != pipeline::TextureTarget::kCubeMap)
    throw Error(ErrorKind::kInvalidArgument, "sphere map: needs a cube map to make it from");
  pipeline::Sampler linear;
  linear.min_filter = linear.mag_filter = pipeline::TextureFilter::kLinear;
  linear.wrap_s = linear.wrap_t = pipeline::TextureWrap::kClampToEdge;
  const std::size_t n = static_cast<std::size_t>(size);
  std::vector<float> texels(n * n * 4);
  const glm::vec3 zero(0);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::vec2 st{(static_cast<float>(x) + 0.5f) / static_cast<float>(size),
                         (static_cast<float>(y) + 0.5f) / static_cast<float>(size)};
      const glm::vec4 c =
          pipeline::texture_cube(cube, linear, eye_to_world * sphere_map_direction(st), zero, zero);
      std::copy_n(&c[0], 4, &texels[(static_cast<std::size_t>(y) * n + x) * 4]);
    }
  pipeline::Texture map(pipeline::TextureTarget::k2d, pipeline::TextureFormat::kRgba32f);
  map.set_image(0, size, size, 1, std::span<const float>(texels));
  map.generate_mipmaps();
  return map;
}

pipeline::Texture normalization_cube_map(int size) {
  if (size < 1 || size > 4096)
    throw_invalid_argument("cube map size", size, "must be in [1, 4096]");
  pipeline::Texture cube(pipeline::TextureTarget::kCubeMap, pipeline::TextureFormat::kRgb8);
  const std::size_t n = static_cast<std::size_t>(size);
  std::vector<std::uint8_t> data(n * n * 3);
  for (int f = 0; f < pipeline::kCubeFaces; ++f) {
    const auto face = static_cast<pipeline::CubeFace>(f);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        // The direction through texel (x, y)'s centre: GL's table read backwards.
        const float sc = 2 * (static_cast<float>(x) + 0.5f) / static_cast<float>(size) - 1;
        const float tc = 2 * (static_cast<float>(y) + 0.5f) / static_cast<float>(size) - 1;
        glm::vec3 d{0, 0, 1};
        switch (face) {
          case pipeline::CubeFace::kPositiveX:
            d = {1, -tc, -sc};
            break;
          case pipeline::CubeFace::kNegativeX:
            d = {-1, -tc, sc};
            break;
          case pipeline::CubeFace::kPositiveY:
            d = {sc, 1, tc};
            break;
          case pipeline::CubeFace::kNegativeY:
            d = {sc, -1, -tc};
            break;
          case pipeline::CubeFace::kPositiveZ:
            d = {sc, -tc, 1};
            break;
          case pipeline::CubeFace::kNegativeZ:
            d = {-sc, -tc, -1};
            break;
        }
        const glm::vec3 c = 0.5f * (glm::normalize(d) + 1.0f);
        std::uint8_t* texel = &data[(static_cast<std::size_t>(y) * n + x) * 3];
        for (int k = 0; k < 3; ++k) texel[k] = static_cast<std::uint8_t>(std::lround(c[k] * 255));
      }
    cube.set_image(0, size, size, 1, std::span<const std::uint8_t>(data), face);
  }
  return cube;
}

namespace {

glm::vec4 lookup(const Environment& e, glm::vec3 eye_direction, glm::vec3 dx,
                 glm::vec3 dy) noexcept {
  if (e.sphere) {
    // The coordinates' derivatives from the direction's change across the quad.
    const glm::vec2 st = sphere_map_coordinates(eye_direction);
    const glm::vec2 sx = sphere_map_coordinates(eye_direction + dx) - st,
                    sy = sphere_map_coordinates(eye_direction + dy) - st;
    return pipeline::texture_grad(*e.sphere, e.sampler, {st, 0}, {sx, 0}, {sy, 0});
  }
  return pipeline::texture_cube(*e.cube, e.sampler, e.eye_to_world * eye_direction,
                                e.eye_to_world * dx, e.eye_to_world * dy);
}

}  // namespace

glm::vec4 environment_color(const Environment& e, glm::vec4 lit, glm::vec3 n, glm::vec3 v,
                            glm::vec3 dndx, glm::vec3 dndy) noexcept {
  const glm::vec3 r = reflection_direction(n, v);
  // How R turns across the quad (the normal's change dominates on a curved mirror).
  const glm::vec3 rx = reflection_direction(glm::normalize(n + dndx), v) - r,
                  ry = reflection_direction(glm::normalize(n + dndy), v) - r;
  glm::vec3 env = glm::vec3(lookup(e, r, rx, ry));
  if (e.refraction_ratio > 0) {
    const float eta = e.refraction_ratio;
    const glm::vec3 t = glm::refract(-v, n, eta);
    const float f0 = ((1 - eta) / (1 + eta)) * ((1 - eta) / (1 + eta));
    const float cosine = std::max(glm::dot(n, v), 0.0f);
    const float fresnel = f0 + (1 - f0) * std::pow(1 - cosine, 5.0f);
    if (glm::dot(t, t) > 0) {
      const glm::vec3 tx = glm::refract(-v, glm::normalize(n + dndx), eta) - t,
                      ty = glm::refract(-v, glm::normalize(n + dndy), eta) - t;
      env = fresnel * env + (1 - fresnel) * glm::vec3(lookup(e, t, tx, ty));
    }
  }
  const float k = e.reflectivity;
  return {(1 - k) * glm::vec3(lit) + k * env, lit.a};
}

void EnvironmentPhongFragmentShader::shade_batch(const pipeline::Fragment<6>* f, int count,
                                                 glm::vec4* colors) const noexcept {
  phong_batch(*program, f, count, colors);
  const LitUniforms& u = program->uniforms;
  for (int i = 0; i < count; ++i) {
    const auto& a = f[i].varyings;
    const glm::vec3 p{a[0], a[1], a[2]};
    glm::vec3 n{a[3], a[4], a[5]};
    const float length = glm::length(n);
    n = length > 0 ? n / length : glm::vec3(0, 0, 1);
    if (!f[i].front_facing && u.two_sided) n = -n;
    const float pl = glm::length(p);
    const glm::vec3 v = pl > 0 ? -p / pl : glm::vec3(0, 0, 1);
    const glm::vec3 dndx{f[i].ddx[3], f[i].ddx[4], f[i].ddx[5]},
        dndy{f[i].ddy[3], f[i].ddy[4], f[i].ddy[5]};
    const glm::vec4 c =
        environment_color(*environment, colors[i], n, v, dndx / std::max(length, 1e-12f),
                          dndy / std::max(length, 1e-12f));
    colors[i] = fogged(u, c, std::abs(p.z));
  }
}

void draw_environment_mapped(pipeline::Renderer& renderer, pipeline::Framebuffer& fb,
                             const geom::Mesh& mesh, const LitProgram& program,
                             const Environment& environment) {
  if (environment.sphere
          ? environment.sphere->target() != pipeline::TextureTarget::k2d
          : !environment.cube || environment.cube->target() != pipeline::TextureTarget::kCubeMap)
    throw Error(ErrorKind::kInvalidArgument,
                "environment map: needs a cube map or a 2D sphere map");
  std::vector<std::uint32_t> indices;
  const std::vector<LitVertex> vertices = lit_vertices(mesh, indices);
  if (indices.empty()) return;
  pipeline::DrawCall<LitVertex> call;
  call.vertices = vertices;
  call.indices = indices;
  pipeline::VaryingLayout<6> layout;
  layout.derivatives = true;
  renderer.draw(fb, call, PhongVertexShader{&program},
                EnvironmentPhongFragmentShader{&program, &environment}, layout);
}

}  // namespace facet::shading
