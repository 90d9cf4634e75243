// Drawing lit meshes with the built-in shaders.
#include "facet/shading/lit_shaders.hpp"

#include <algorithm>

#include "facet/core/error.hpp"
#include "facet/geom/normals.hpp"

namespace facet::shading {

std::vector<LitVertex> lit_vertices(const geom::Mesh& mesh, std::vector<std::uint32_t>& indices) {
  geom::Mesh smooth;
  if (mesh.normals.empty())
    smooth = geom::with_vertex_normals(mesh);  // validates
  else
    mesh.validate();
  const geom::Mesh& m = mesh.normals.empty() ? smooth : mesh;
  std::vector<LitVertex> vertices(m.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = {m.positions[i], m.normals[i]};
  indices = m.indices;
  return vertices;
}

LitProgram::LitProgram(const LitUniforms& u)
    : uniforms(u),
      front(prepare_lighting(u.model, u.lights, u.front)),
      back(prepare_lighting(u.model, u.lights, u.back)) {
  if (!u.shadow) return;
  if (u.shadow->map == nullptr || u.shadow->light < 0 ||
      u.shadow->light >= static_cast<int>(u.lights.size()))
    throw_invalid_argument("shadow light", u.shadow->light, "must name one of the lights");
  std::vector<Light> rest = u.lights;
  rest.erase(rest.begin() + u.shadow->light);
  const Light only[] = {u.lights[static_cast<std::size_t>(u.shadow->light)]};
  front_rest = prepare_lighting(u.model, rest, u.front);
  back_rest = prepare_lighting(u.model, rest, u.back);
  front_shadowed = prepare_lighting(u.model, only, u.front);
  back_shadowed = prepare_lighting(u.model, only, u.back);
  front_shadowed.base = back_shadowed.base = glm::vec3(0);
}

namespace {

// The Phong lighting of one batch in lanes of type F, unfogged; lanes past `count` repeat the
// first fragment.
template <typename F, int N>
void phong_lanes(const LitProgram& program, const pipeline::Fragment<N>* f, int count,
                 glm::vec4* colors) noexcept {
  using Mask = simd::Mask<F>;
  const LitUniforms& u = program.uniforms;
  F v[6];
  Mask back{};
  for (int i = 0; i < simd::kWidth<F>; ++i) {
    const pipeline::Fragment<N>& g = f[i < count ? i : 0];
    for (int k = 0; k < 6; ++k) v[k][i] = g.varyings[static_cast<std::size_t>(k)];
    back[i] = u.two_sided && !g.front_facing ? -1 : 0;
  }
  const simd::Vec3<F> p{v[0], v[1], v[2]};
  simd::Vec3<F> n{v[3], v[4], v[5]};
  const F length = simd::sqrt(dot(n, n));
  n = simd::select(length > 0.0f, n * (1.0f / length), simd::broadcast<F>({0, 0, 1}));
  bool any_back = false, any_front = false;
  for (int i = 0; i < count; ++i) (back[i] ? any_back : any_front) = true;
  simd::Vec3<F> c;
  if (u.shadow) {
    // The shadowing light's share scaled by each point's visibility, then the clamp.
    F visibility;
    for (int i = 0; i < simd::kWidth<F>; ++i) {
      const glm::vec4 world = u.shadow->eye_to_world * glm::vec4(p.x[i], p.y[i], p.z[i], 1);
      visibility[i] = i < count ? shadow_visibility(*u.shadow->map, glm::vec3(world)) : 1.0f;
    }
    auto shadowed = [&](const SurfaceLighting& rest, const SurfaceLighting& only,
                        const simd::Vec3<F>& normal) {
      const simd::Vec3<F> a = light_sum(rest, p, normal), b = light_sum(only, p, normal);
      const simd::Vec3<F> sum = a + b * visibility;
      return simd::Vec3<F>{simd::clamp01(sum.x), simd::clamp01(sum.y), simd::clamp01(sum.z)};
    };
    if (any_front) c = shadowed(program.front_rest, program.front_shadowed, n);
    if (any_back) {
      const simd::Vec3<F> b = shadowed(program.back_rest, program.back_shadowed, -n);
      c = any_front ? simd::select(back, b, c) : b;
    }
  } else {
    if (any_front) c = lit_color(program.front, p, n);
    if (any_back) {
      const simd::Vec3<F> b = lit_color(program.back, p, -n);
      c = any_front ? simd::select(back, b, c) : b;
    }
  }
  for (int i = 0; i < count; ++i) {
    const float alpha = back[i] ? program.back.alpha : program.front.alpha;
    colors[i] = {c.x[i], c.y[i], c.z[i], alpha};
  }
}

// Flattened: the lighting equation and its pow inlined, their lane constants hoisted.
template <int N>
[[gnu::flatten]] void phong4(const LitProgram& program, const pipeline::Fragment<N>* f, int count,
                             glm::vec4* colors) noexcept {
  phong_lanes<simd::F4>(program, f, count, colors);
}

template <int N>
FACET_TARGET_AVX2 [[gnu::flatten]] void phong8(const LitProgram& program,
                                               const pipeline::Fragment<N>* f, int count,
                                               glm::vec4* colors) noexcept {
  phong_lanes<simd::F8>(program, f, count, colors);
}

}  // namespace

template <int N>
void phong_batch(const LitProgram& program, const pipeline::Fragment<N>* f, int count,
                 glm::vec4* colors) noexcept {
  if (simd::avx2()) {
    phong8(program, f, count, colors);
    return;
  }
  for (int i = 0; i < count; i += 4) phong4(program, f + i, std::min(4, count - i), colors + i);
}
template void phong_batch<6>(const LitProgram&, const pipeline::Fragment<6>*, int,
                             glm::vec4*) noexcept;
template void phong_batch<8>(const LitProgram&, const pipeline::Fragment<8>*, int,
                             glm::vec4*) noexcept;

void PhongFragmentShader::shade_batch(const pipeline::Fragment<6>* f, int count,
                                      glm::vec4* colors) const noexcept {
  phong_batch(*program, f, count, colors);
  if (!program->uniforms.fog) return;
  for (int i = 0; i < count; ++i)
    colors[i] = apply_fog(*program->uniforms.fog, colors[i], std::abs(f[i].varyings[2]));
}

void draw_lit(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const geom::Mesh& mesh,
              const LitUniforms& uniforms, ShadingMode mode) {
  draw_lit(renderer, fb, mesh, LitProgram(uniforms), mode);
}

void draw_lit(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const geom::Mesh& mesh,
              const LitProgram& program, ShadingMode mode) {
  std::vector<std::uint32_t> indices;
  const std::vector<LitVertex> vertices = lit_vertices(mesh, indices);
  if (indices.empty()) return;
  pipeline::DrawCall<LitVertex> call;
  call.vertices = vertices;
  call.indices = indices;
  if (mode == ShadingMode::kPhong) {
    renderer.draw(fb, call, PhongVertexShader{&program}, PhongFragmentShader{&program});
    return;
  }
  pipeline::VaryingLayout<9> layout;
  if (mode == ShadingMode::kFlat) {
    // The colours from the provoking vertex; the fog depth still varies across the face.
    std::fill(layout.modes.begin(), layout.modes.end() - 1, pipeline::Interpolation::kFlat);
  }
  renderer.draw(fb, call, GouraudVertexShader{&program}, GouraudFragmentShader{&program}, layout);
}

}  // namespace facet::shading
