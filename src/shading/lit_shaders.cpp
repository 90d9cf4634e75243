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

void draw_lit(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const geom::Mesh& mesh,
              const LitUniforms& uniforms, ShadingMode mode) {
  std::vector<std::uint32_t> indices;
  const std::vector<LitVertex> vertices = lit_vertices(mesh, indices);
  if (indices.empty()) return;
  pipeline::DrawCall<LitVertex> call;
  call.vertices = vertices;
  call.indices = indices;
  if (mode == ShadingMode::kPhong) {
    renderer.draw(fb, call, PhongVertexShader{&uniforms}, PhongFragmentShader{&uniforms});
    return;
  }
  pipeline::VaryingLayout<9> layout;
  if (mode == ShadingMode::kFlat) {
    // The colours from the provoking vertex; the fog depth still varies across the face.
    std::fill(layout.modes.begin(), layout.modes.end() - 1, pipeline::Interpolation::kFlat);
  }
  renderer.draw(fb, call, GouraudVertexShader{&uniforms}, GouraudFragmentShader{&uniforms}, layout);
}

}  // namespace facet::shading
