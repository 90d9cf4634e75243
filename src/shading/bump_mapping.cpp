// Perturbed normals from height maps and normal maps.
#include "facet/shading/bump_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/normals.hpp"
#include "facet/geom/tangents.hpp"

namespace facet::shading {

glm::vec3 blinn_normal(glm::vec3 n, glm::vec3 pu, glm::vec3 pv, float du, float dv) noexcept {
  const glm::vec3 scaled = n * glm::length(glm::cross(pu, pv));  // n = pu × pv in length
  return scaled + du * glm::cross(n, pv) - dv * glm::cross(n, pu);
}

glm::vec2 height_gradient(const BumpMap& bump, glm::vec2 st) noexcept {
  const pipeline::Texture& t = *bump.texture;
  const float hs = 1.0f / static_cast<float>(t.width()), ht = 1.0f / static_cast<float>(t.height());
  auto h = [&](float s, float tt) {
    return pipeline::texture_lod(t, bump.sampler, {s, tt, 0}, 0).r;
  };
  return bump.scale * glm::vec2((h(st.s + hs, st.t) - h(st.s - hs, st.t)) / (2 * hs),
                                (h(st.s, st.t + ht) - h(st.s, st.t - ht)) / (2 * ht));
}

pipeline::Texture normal_map_from_height(const pipeline::Texture& height, float scale) {
  if (height.target() != pipeline::TextureTarget::k2d || height.level_count() == 0)
    throw Error(ErrorKind::kInvalidArgument, "normal map: needs a 2D height texture");
  const pipeline::TextureLevel& l = height.level(0);
  const int w = l.width, hgt = l.height;
  std::vector<std::uint8_t> data(static_cast<std::size_t>(w) * hgt * 3);
  auto at = [&](int x, int y) { return l.at((x + w) % w, (y + hgt) % hgt).r; };
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      const float ds = (at(x + 1, y) - at(x - 1, y)) * 0.5f * static_cast<float>(w);
      const float dt = (at(x, y + 1) - at(x, y - 1)) * 0.5f * static_cast<float>(hgt);
      const glm::vec3 n = glm::normalize(glm::vec3(-scale * ds, -scale * dt, 1));
      std::uint8_t* texel = &data[(static_cast<std::size_t>(y) * w + x) * 3];
      for (int k = 0; k < 3; ++k)
        texel[k] = static_cast<std::uint8_t>(std::lround((n[k] + 1) * 0.5f * 255));
    }
  pipeline::Texture out(pipeline::TextureTarget::k2d, pipeline::TextureFormat::kRgb8);
  out.set_image(0, w, hgt, 1, std::span<const std::uint8_t>(data));
  out.generate_mipmaps();
  return out;
}

pipeline::ShadedVertex<14> BumpVertexShader::operator()(const BumpVertex& v) const noexcept {
  const pipeline::ShadedVertex<6> lit = PhongVertexShader{program}({v.position, v.normal});
  const glm::mat3 m(program->uniforms.modelview);
  const glm::vec3 pu = m * v.pu, pv = m * v.pv;
  pipeline::ShadedVertex<14> out;
  out.position = lit.position;
  std::copy(lit.varyings.begin(), lit.varyings.end(), out.varyings.begin());
  out.varyings[6] = v.texcoord.s;
  out.varyings[7] = v.texcoord.t;
  for (int k = 0; k < 3; ++k) {
    out.varyings[static_cast<std::size_t>(8 + k)] = pu[k];
    out.varyings[static_cast<std::size_t>(11 + k)] = pv[k];
  }
  return out;
}

void BumpFragmentShader::shade_batch(const pipeline::Fragment<14>* f, int count,
                                     glm::vec4* colors) const noexcept {
  // The perturbed normals into Phong's six varyings, then Phong's batch.
  std::array<pipeline::Fragment<6>, pipeline::kFragmentBatch> lit;
  for (int i = 0; i < count; ++i) {
    const auto& a = f[i].varyings;
    glm::vec3 n{a[3], a[4], a[5]};
    const float length = glm::length(n);
    n = length > 0 ? n / length : glm::vec3(0, 0, 1);
    const glm::vec3 pu{a[8], a[9], a[10]}, pv{a[11], a[12], a[13]};
    const glm::vec2 st{a[6], a[7]};
    glm::vec3 perturbed{0, 0, 1};
    if (bump->method == BumpMethod::kHeight) {
      const glm::vec2 d = height_gradient(*bump, st);
      perturbed = blinn_normal(n, pu, pv, d.x, d.y);
    } else {
      const glm::vec3 texel = glm::vec3(pipeline::texture_lod(
          *bump->texture, bump->sampler, {st, 0},
          pipeline::query_lod(*bump->texture, bump->sampler, {f[i].ddx[6], f[i].ddx[7], 0},
                              {f[i].ddy[6], f[i].ddy[7], 0})));
      const glm::vec3 local = texel * 2.0f - 1.0f;
      glm::vec3 t = pu - n * glm::dot(n, pu);
      const float tl = glm::length(t);
      t = tl > 0 ? t / tl : glm::vec3(1, 0, 0);
      glm::vec3 b = glm::cross(n, t);
      if (glm::dot(b, pv) < 0) b = -b;
      perturbed = local.x * t + local.y * b + local.z * n;
    }
    pipeline::Fragment<6>& g = lit[static_cast<std::size_t>(i)];
    g.front_facing = f[i].front_facing;
    g.frag_coord = f[i].frag_coord;
    g.varyings = {a[0], a[1], a[2], perturbed.x, perturbed.y, perturbed.z};
    std::copy_n(f[i].ddx.begin(), 3, g.ddx.begin());  // the position's, for a projector
    std::copy_n(f[i].ddy.begin(), 3, g.ddy.begin());
  }
  phong_batch(*program, lit.data(), count, colors);
  for (int i = 0; i < count; ++i) {
    const pipeline::Fragment<14>& g = f[i];
    const glm::vec4 c = apply_textures(units, colors[i], {g.varyings[6], g.varyings[7]},
                                       {g.ddx[6], g.ddx[7]}, {g.ddy[6], g.ddy[7]});
    colors[i] = fogged(program->uniforms, c, std::abs(g.varyings[2]));
  }
}

void draw_bump_mapped(pipeline::Renderer& renderer, pipeline::Framebuffer& fb,
                      const geom::Mesh& mesh, const LitProgram& program, const BumpMap& bump,
                      std::span<const pipeline::TextureUnit> units) {
  if (!bump.texture) throw Error(ErrorKind::kInvalidArgument, "bump map: no texture");
  for (const pipeline::TextureUnit& u : units)
    if (u.texture == nullptr)
      throw Error(ErrorKind::kInvalidArgument, "bump map: a texture unit has no texture");
  const geom::Mesh smooth = mesh.normals.empty() ? geom::with_vertex_normals(mesh) : mesh;
  const std::vector<geom::SurfaceTangents> tangents = geom::surface_tangents(smooth);
  if (smooth.indices.empty()) return;
  std::vector<BumpVertex> vertices(smooth.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i] = {smooth.positions[i], smooth.normals[i], smooth.texcoords[i], tangents[i].pu,
                   tangents[i].pv};
  pipeline::DrawCall<BumpVertex> call;
  call.vertices = vertices;
  call.indices = smooth.indices;
  pipeline::VaryingLayout<14> layout;
  layout.derivatives = true;
  renderer.draw(fb, call, BumpVertexShader{&program}, BumpFragmentShader{&program, &bump, units},
                layout);
}

}  // namespace facet::shading
