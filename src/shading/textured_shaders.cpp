// Drawing textured meshes with the built-in shaders.
#include "facet/shading/textured_shaders.hpp"

#include <algorithm>

#include "facet/core/error.hpp"
#include "facet/geom/normals.hpp"

namespace facet::shading {

void TexturedPhongFragmentShader::shade_batch(const pipeline::Fragment<8>* f, int count,
                                              glm::vec4* colors) const noexcept {
  phong_batch(*program, f, count, colors);
  for (int i = 0; i < count; ++i) {
    const pipeline::Fragment<8>& g = f[i];
    const glm::vec4 c = apply_textures(units, colors[i], {g.varyings[6], g.varyings[7]},
                                       {g.ddx[6], g.ddx[7]}, {g.ddy[6], g.ddy[7]});
    colors[i] = fogged(program->uniforms, c, std::abs(g.varyings[2]));
  }
}

namespace {

void check(const geom::Mesh& mesh, std::span<const pipeline::TextureUnit> units) {
  if (mesh.texcoords.empty() && !mesh.positions.empty())
    throw Error(ErrorKind::kInvalidArgument, "textured mesh: it has no texture coordinates");
  for (const pipeline::TextureUnit& u : units)
    if (u.texture == nullptr)
      throw Error(ErrorKind::kInvalidArgument, "textured mesh: a texture unit has no texture");
}

}  // namespace

std::vector<TexturedVertex> textured_vertices(const geom::Mesh& mesh,
                                              std::vector<std::uint32_t>& indices) {
  geom::Mesh smooth;
  if (mesh.normals.empty())
    smooth = geom::with_vertex_normals(mesh);  // validates
  else
    mesh.validate();
  const geom::Mesh& m = mesh.normals.empty() ? smooth : mesh;
  std::vector<TexturedVertex> vertices(m.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i] = {m.positions[i], m.normals[i],
                   m.texcoords.empty() ? glm::vec2(0) : m.texcoords[i],
                   m.colors.empty() ? glm::vec4(1) : m.colors[i]};
  indices = m.indices;
  return vertices;
}

void draw_textured(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const geom::Mesh& mesh,
                   std::span<const pipeline::TextureUnit> units, const LitProgram& program,
                   ShadingMode mode) {
  check(mesh, units);
  std::vector<std::uint32_t> indices;
  const std::vector<TexturedVertex> vertices = textured_vertices(mesh, indices);
  if (indices.empty()) return;
  pipeline::DrawCall<TexturedVertex> call;
  call.vertices = vertices;
  call.indices = indices;
  if (mode == ShadingMode::kPhong) {
    pipeline::VaryingLayout<8> layout;
    layout.derivatives = true;
    renderer.draw(fb, call, TexturedPhongVertexShader{&program},
                  TexturedPhongFragmentShader{&program, units}, layout);
    return;
  }
  if (!program.filtered.empty()) {
    pipeline::VaryingLayout<kTexturedFilteredGouraudVaryings> layout;
    const auto lit = filtered_gouraud_layout(mode);
    std::copy(lit.modes.begin(), lit.modes.end(), layout.modes.begin());
    layout.derivatives = true;
    renderer.draw(fb, call, TexturedFilteredGouraudVertexShader{&program},
                  TexturedFilteredGouraudFragmentShader{&program, units}, layout);
    return;
  }
  pipeline::VaryingLayout<11> layout;
  layout.derivatives = true;
  if (mode == ShadingMode::kFlat)  // the colours from the provoking vertex
    std::fill(layout.modes.begin(), layout.modes.begin() + 8, pipeline::Interpolation::kFlat);
  renderer.draw(fb, call, TexturedGouraudVertexShader{&program},
                TexturedGouraudFragmentShader{&program, units}, layout);
}

void draw_textured_unlit(pipeline::Renderer& renderer, pipeline::Framebuffer& fb,
                         const geom::Mesh& mesh, std::span<const pipeline::TextureUnit> units,
                         const glm::mat4& projection, const glm::mat4& modelview, glm::vec4 tint,
                         const std::optional<Fog>& fog) {
  check(mesh, units);
  mesh.validate();
  std::vector<TexturedVertex> vertices(mesh.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i] = {mesh.positions[i], glm::vec3(0), mesh.texcoords[i],
                   mesh.colors.empty() ? glm::vec4(1) : mesh.colors[i]};
  if (mesh.indices.empty()) return;
  pipeline::DrawCall<TexturedVertex> call;
  call.vertices = vertices;
  call.indices = mesh.indices;
  pipeline::VaryingLayout<7> layout;
  layout.derivatives = true;
  renderer.draw(fb, call, TexturedUnlitVertexShader{projection, modelview, tint},
                TexturedUnlitFragmentShader{units, &fog}, layout);
}

}  // namespace facet::shading
