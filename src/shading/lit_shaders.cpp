// Drawing lit meshes with the built-in shaders.
#include "facet/shading/lit_shaders.hpp"

#include <algorithm>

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
      back(prepare_lighting(u.model, u.lights, u.back)) {}

// Flattened: the lighting equation and its pow inlined, their lane constants hoisted.
[[gnu::flatten]] void PhongFragmentShader::shade_batch(const pipeline::Fragment<6>* f, int count,
                                                       glm::vec4* colors) const noexcept {
  using simd::F4;
  // The fragments' varyings in lanes; lanes past `count` repeat the first fragment.
  F4 v[6];
  std::int32_t back_bits[simd::kLanes];
  const LitUniforms& u = program->uniforms;
  for (int i = 0; i < simd::kLanes; ++i) {
    const pipeline::Fragment<6>& g = f[i < count ? i : 0];
    for (int k = 0; k < 6; ++k) v[k][i] = g.varyings[static_cast<std::size_t>(k)];
    back_bits[i] = u.two_sided && !g.front_facing ? -1 : 0;
  }
  const simd::Vec3<F4> p{v[0], v[1], v[2]};
  simd::Vec3<F4> n{v[3], v[4], v[5]};
  const F4 length = simd::sqrt(dot(n, n));
  n = simd::select(length > 0.0f, n * (1.0f / length), simd::broadcast<F4>({0, 0, 1}));
  const simd::I4 back{back_bits[0], back_bits[1], back_bits[2], back_bits[3]};
  simd::Vec3<F4> c;
  float alpha[2] = {program->front.alpha, program->front.alpha};
  const bool any_back = back[0] | back[1] | back[2] | back[3];
  const bool any_front = !(back[0] & back[1] & back[2] & back[3]);
  if (any_front) c = lit_color(program->front, p, n);
  if (any_back) {
    const simd::Vec3<F4> b = lit_color(program->back, p, -n);
    c = any_front ? simd::select(back, b, c) : b;
    alpha[1] = program->back.alpha;
  }
  for (int i = 0; i < count; ++i) {
    colors[i] = fogged(u, {c.x[i], c.y[i], c.z[i], alpha[back[i] ? 1 : 0]}, std::abs(p.z[i]));
  }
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
