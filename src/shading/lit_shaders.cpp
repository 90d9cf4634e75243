// Drawing lit meshes with the built-in shaders.
#include "facet/shading/lit_shaders.hpp"

#include <algorithm>
#include <array>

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
  const int n = static_cast<int>(u.lights.size());
  if (u.shadow && (u.shadow->map == nullptr || u.shadow->light < 0 || u.shadow->light >= n))
    throw_invalid_argument("shadow light", u.shadow ? u.shadow->light : 0,
                           "must name one of the lights");
  if (u.projector) {
    const int l = u.projector->light;
    if (u.projector->projector == nullptr || !u.projector->projector->slide || l < 0 || l >= n)
      throw_invalid_argument("projector light", l, "must name one of the lights");
    if (u.lights[static_cast<std::size_t>(l)].position.w == 0)
      throw_invalid_argument("projector light", l, "must be a point or spot light");
  }
  std::vector<int> lights;
  if (u.shadow) lights.push_back(u.shadow->light);
  if (u.projector && (!u.shadow || u.projector->light != u.shadow->light))
    lights.push_back(u.projector->light);
  if (lights.empty()) return;
  std::vector<Light> rest;
  for (int i = 0; i < n; ++i)
    if (std::find(lights.begin(), lights.end(), i) == lights.end())
      rest.push_back(u.lights[static_cast<std::size_t>(i)]);
  front_rest = prepare_lighting(u.model, rest, u.front);
  back_rest = prepare_lighting(u.model, rest, u.back);
  for (int l : lights) {
    const Light only[] = {u.lights[static_cast<std::size_t>(l)]};
    FilteredLight f{l, prepare_lighting(u.model, only, u.front),
                    prepare_lighting(u.model, only, u.back)};
    f.front.base = f.back.base = glm::vec3(0);
    if (u.projector && u.projector->light == l)
      f.eye_to_slide = u.projector->projector->world_to_slide * u.projector->eye_to_world;
    filtered.push_back(std::move(f));
  }
}

glm::vec3 light_filter(const LitProgram& program, std::size_t k, glm::vec3 p, glm::vec3 dpdx,
                       glm::vec3 dpdy) noexcept {
  const LitUniforms& u = program.uniforms;
  const LitProgram::FilteredLight& light = program.filtered[k];
  glm::vec3 s(1);
  if (u.shadow && u.shadow->light == light.light)
    s *= shadow_visibility(*u.shadow->map, glm::vec3(u.shadow->eye_to_world * glm::vec4(p, 1)));
  if (u.projector && u.projector->light == light.light) {
    // The position's derivatives carried linearly (w = 0) give the slide coordinates' own.
    const glm::mat4& m = light.eye_to_slide;
    s *= projected_color(*u.projector->projector, m * glm::vec4(p, 1), m * glm::vec4(dpdx, 0),
                         m * glm::vec4(dpdy, 0));
  }
  return s;
}

pipeline::ShadedVertex<kFilteredGouraudVaryings> FilteredGouraudVertexShader::operator()(
    const LitVertex& v) const noexcept {
  const LitUniforms& u = program->uniforms;
  const glm::vec4 eye = u.modelview * glm::vec4(v.position, 1);
  const glm::vec3 p = glm::vec3(eye) / eye.w;
  const glm::vec3 n = glm::normalize(u.normal_matrix * v.normal);
  pipeline::ShadedVertex<kFilteredGouraudVaryings> out;
  out.position = u.projection * eye;
  out.varyings.fill(0);
  auto put = [&](std::size_t at, const SurfaceLighting& s, glm::vec3 normal, bool alpha) {
    const glm::vec4 c = lit_color(s, p, normal);
    for (std::size_t i = 0; i < (alpha ? 4u : 3u); ++i)
      out.varyings[at + i] = c[static_cast<glm::length_t>(i)];
  };
  put(0, program->front_rest, n, true);
  put(4, u.two_sided ? program->back_rest : program->front_rest, u.two_sided ? -n : n, true);
  out.varyings[3] = program->front.alpha;
  out.varyings[7] = u.two_sided ? program->back.alpha : program->front.alpha;
  out.varyings[8] = -p.z;
  out.varyings[9] = p.x;
  out.varyings[10] = p.y;
  out.varyings[11] = p.z;
  for (std::size_t k = 0; k < program->filtered.size(); ++k) {
    const LitProgram::FilteredLight& light = program->filtered[k];
    put(12 + 6 * k, light.front, n, false);
    put(15 + 6 * k, u.two_sided ? light.back : light.front, u.two_sided ? -n : n, false);
  }
  return out;
}

glm::vec4 filtered_gouraud_color(const LitProgram& program, const float* v, const float* ddx,
                                 const float* ddy, bool front_facing) noexcept {
  const std::size_t o = front_facing ? 0 : 4;
  glm::vec3 c(v[o], v[o + 1], v[o + 2]);
  const glm::vec3 p(v[9], v[10], v[11]);
  for (std::size_t k = 0; k < program.filtered.size(); ++k) {
    const float* terms = v + 12 + 6 * k + (front_facing ? 0 : 3);
    c += glm::vec3(terms[0], terms[1], terms[2]) *
         light_filter(program, k, p, {ddx[9], ddx[10], ddx[11]}, {ddy[9], ddy[10], ddy[11]});
  }
  return {glm::clamp(c, 0.0f, 1.0f), v[o + 3]};
}

pipeline::VaryingLayout<kFilteredGouraudVaryings> filtered_gouraud_layout(ShadingMode mode) {
  pipeline::VaryingLayout<kFilteredGouraudVaryings> layout;
  layout.derivatives = true;  // the position's, for a slide's mipmaps
  if (mode == ShadingMode::kFlat) {
    // The colours from the provoking vertex; depth and position still vary across the face.
    std::fill(layout.modes.begin(), layout.modes.begin() + 8, pipeline::Interpolation::kFlat);
    std::fill(layout.modes.begin() + 12, layout.modes.end(), pipeline::Interpolation::kFlat);
  }
  return layout;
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
  if (!program.filtered.empty()) {
    // Each filtered light's share scaled per point — by its visibility in the shadow map, by
    // the slide's colour — then the clamp.
    std::array<simd::Vec3<F>, 2> scale;
    for (std::size_t k = 0; k < program.filtered.size(); ++k) {
      for (int i = 0; i < simd::kWidth<F>; ++i) {
        glm::vec3 s(1);
        if (i < count) {
          const pipeline::Fragment<N>& g = f[i];
          s = light_filter(program, k, {p.x[i], p.y[i], p.z[i]}, {g.ddx[0], g.ddx[1], g.ddx[2]},
                           {g.ddy[0], g.ddy[1], g.ddy[2]});
        }
        scale[k].x[i] = s.x;
        scale[k].y[i] = s.y;
        scale[k].z[i] = s.z;
      }
    }
    auto filtered = [&](bool front_side, const simd::Vec3<F>& normal) {
      simd::Vec3<F> sum = light_sum(front_side ? program.front_rest : program.back_rest, p, normal);
      for (std::size_t k = 0; k < program.filtered.size(); ++k) {
        const LitProgram::FilteredLight& light = program.filtered[k];
        const simd::Vec3<F> b = light_sum(front_side ? light.front : light.back, p, normal);
        sum = sum + simd::Vec3<F>{b.x * scale[k].x, b.y * scale[k].y, b.z * scale[k].z};
      }
      return simd::Vec3<F>{simd::clamp01(sum.x), simd::clamp01(sum.y), simd::clamp01(sum.z)};
    };
    if (any_front) c = filtered(true, n);
    if (any_back) {
      const simd::Vec3<F> b = filtered(false, -n);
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
template <int N>
FACET_TARGET_AVX512 [[gnu::flatten]] void phong8_avx512(const LitProgram& program,
                                                        const pipeline::Fragment<N>* f, int count,
                                                        glm::vec4* colors) noexcept {
  phong_lanes<simd::F8>(program, f, count, colors);
}

}  // namespace

template <int N>
void phong_batch(const LitProgram& program, const pipeline::Fragment<N>* f, int count,
                 glm::vec4* colors) noexcept {
  if (simd::avx512()) {
    phong8_avx512(program, f, count, colors);
    return;
  }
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
    pipeline::VaryingLayout<6> layout;
    layout.derivatives = program.uniforms.projector.has_value();  // for the slide's mipmaps
    renderer.draw(fb, call, PhongVertexShader{&program}, PhongFragmentShader{&program}, layout);
    return;
  }
  if (!program.filtered.empty()) {
    renderer.draw(fb, call, FilteredGouraudVertexShader{&program},
                  FilteredGouraudFragmentShader{&program}, filtered_gouraud_layout(mode));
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
