// The built-in shaders with textures: the unlit colour, or the lit one (flat, Gouraud or Phong,
// lit_shaders.hpp), combined with a stack of fixed-function texture units in order
// (texture_environment.hpp: MODULATE, DECAL, BLEND, REPLACE, ADD), then fogged — GL's order
// with a single colour (GL_SINGLE_COLOR: the highlight is textured too). Every unit reads the
// mesh's one set of texture coordinates (s, t), whose screen-space derivatives pick the mipmap
// levels.
#pragma once

#include <span>
#include <vector>

#include "facet/geom/mesh.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/texture_environment.hpp"
#include "facet/shading/lit_shaders.hpp"

namespace facet::shading {

// The colour after each unit in turn.
inline glm::vec4 apply_textures(std::span<const pipeline::TextureUnit> units, glm::vec4 color,
                                glm::vec2 st, glm::vec2 ddx, glm::vec2 ddy) noexcept {
  for (const pipeline::TextureUnit& unit : units)
    color = pipeline::apply_texture_unit(unit, color, {st, 0, 1}, {ddx, 0, 0}, {ddy, 0, 0});
  return color;
}

struct TexturedVertex {
  glm::vec3 position;  // object coordinates
  glm::vec3 normal;
  glm::vec2 texcoord;
  glm::vec4 color{1, 1, 1, 1};  // unlit only
};

// Unlit: the vertex colour times the tint (0–3), the eye depth (4), s and t (5, 6).
struct TexturedUnlitVertexShader {
  glm::mat4 projection, modelview;
  glm::vec4 tint;
  pipeline::ShadedVertex<7> operator()(const TexturedVertex& v) const noexcept {
    const glm::vec4 eye = modelview * glm::vec4(v.position, 1);
    const glm::vec4 c = v.color * tint;
    pipeline::ShadedVertex<7> out;
    out.position = projection * eye;
    out.varyings = {c.r, c.g, c.b, c.a, -eye.z / eye.w, v.texcoord.s, v.texcoord.t};
    return out;
  }
};

struct TexturedUnlitFragmentShader {
  std::span<const pipeline::TextureUnit> units;
  const std::optional<Fog>* fog;
  bool operator()(const pipeline::Fragment<7>& f, glm::vec4& color) const noexcept {
    const auto& v = f.varyings;
    color = apply_textures(units, {v[0], v[1], v[2], v[3]}, {v[5], v[6]}, {f.ddx[5], f.ddx[6]},
                           {f.ddy[5], f.ddy[6]});
    if (*fog) color = apply_fog(**fog, color, std::abs(v[4]));
    return true;
  }
};

// Gouraud (and flat): GouraudVertexShader's nine varyings, then s and t (9, 10).
struct TexturedGouraudVertexShader {
  const LitProgram* program;
  pipeline::ShadedVertex<11> operator()(const TexturedVertex& v) const noexcept {
    const pipeline::ShadedVertex<9> lit = GouraudVertexShader{program}({v.position, v.normal});
    pipeline::ShadedVertex<11> out;
    out.position = lit.position;
    std::copy(lit.varyings.begin(), lit.varyings.end(), out.varyings.begin());
    out.varyings[9] = v.texcoord.s;
    out.varyings[10] = v.texcoord.t;
    return out;
  }
};

struct TexturedGouraudFragmentShader {
  const LitProgram* program;
  std::span<const pipeline::TextureUnit> units;
  bool operator()(const pipeline::Fragment<11>& f, glm::vec4& color) const noexcept {
    const std::size_t o = f.front_facing ? 0 : 4;
    const auto& v = f.varyings;
    color = apply_textures(units, {v[o], v[o + 1], v[o + 2], v[o + 3]}, {v[9], v[10]},
                           {f.ddx[9], f.ddx[10]}, {f.ddy[9], f.ddy[10]});
    color = fogged(program->uniforms, color, std::abs(v[8]));
    return true;
  }
};

// Gouraud (and flat) under shadows or a projector: FilteredGouraudVertexShader's varyings,
// then s and t.
inline constexpr int kTexturedFilteredGouraudVaryings = kFilteredGouraudVaryings + 2;

struct TexturedFilteredGouraudVertexShader {
  const LitProgram* program;
  pipeline::ShadedVertex<kTexturedFilteredGouraudVaryings> operator()(
      const TexturedVertex& v) const noexcept {
    const auto lit = FilteredGouraudVertexShader{program}({v.position, v.normal});
    pipeline::ShadedVertex<kTexturedFilteredGouraudVaryings> out;
    out.position = lit.position;
    std::copy(lit.varyings.begin(), lit.varyings.end(), out.varyings.begin());
    out.varyings[kFilteredGouraudVaryings] = v.texcoord.s;
    out.varyings[kFilteredGouraudVaryings + 1] = v.texcoord.t;
    return out;
  }
};

struct TexturedFilteredGouraudFragmentShader {
  const LitProgram* program;
  std::span<const pipeline::TextureUnit> units;
  bool operator()(const pipeline::Fragment<kTexturedFilteredGouraudVaryings>& f,
                  glm::vec4& color) const noexcept {
    constexpr std::size_t s = kFilteredGouraudVaryings, t = s + 1;
    const auto& v = f.varyings;
    color = filtered_gouraud_color(*program, v.data(), f.ddx.data(), f.ddy.data(), f.front_facing);
    color = apply_textures(units, color, {v[s], v[t]}, {f.ddx[s], f.ddx[t]}, {f.ddy[s], f.ddy[t]});
    color = fogged(program->uniforms, color, std::abs(v[8]));
    return true;
  }
};

// Phong: PhongVertexShader's six varyings, then s and t (6, 7); the lighting in SIMD batches.
struct TexturedPhongVertexShader {
  const LitProgram* program;
  pipeline::ShadedVertex<8> operator()(const TexturedVertex& v) const noexcept {
    const pipeline::ShadedVertex<6> lit = PhongVertexShader{program}({v.position, v.normal});
    pipeline::ShadedVertex<8> out;
    out.position = lit.position;
    std::copy(lit.varyings.begin(), lit.varyings.end(), out.varyings.begin());
    out.varyings[6] = v.texcoord.s;
    out.varyings[7] = v.texcoord.t;
    return out;
  }
};

struct TexturedPhongFragmentShader {
  const LitProgram* program;
  std::span<const pipeline::TextureUnit> units;
  void shade_batch(const pipeline::Fragment<8>* f, int count, glm::vec4* colors) const noexcept;
  bool operator()(const pipeline::Fragment<8>& f, glm::vec4& color) const noexcept {
    shade_batch(&f, 1, &color);
    return true;
  }
};

// The mesh's triangles as textured vertices (normals as lit_vertices makes them; the mesh must
// have texture coordinates: with_texture_coordinates gives any mesh some).
std::vector<TexturedVertex> textured_vertices(const geom::Mesh& mesh,
                                              std::vector<std::uint32_t>& indices);

// Draws a textured mesh with the renderer's current state: lit (`program` set) or unlit, tinted.
// Throws kInvalidArgument when the mesh has no texture coordinates or a unit has no texture.
void draw_textured(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const geom::Mesh& mesh,
                   std::span<const pipeline::TextureUnit> units, const LitProgram& program,
                   ShadingMode mode);
void draw_textured_unlit(pipeline::Renderer& renderer, pipeline::Framebuffer& fb,
                         const geom::Mesh& mesh, std::span<const pipeline::TextureUnit> units,
                         const glm::mat4& projection, const glm::mat4& modelview, glm::vec4 tint,
                         const std::optional<Fog>& fog);

}  // namespace facet::shading

// Compiled in src/shading/fragment_stages*.cpp.
FACET_EXTERN_FRAGMENT_STAGE(7, facet::shading::TexturedUnlitFragmentShader);
FACET_EXTERN_FRAGMENT_STAGE(11, facet::shading::TexturedGouraudFragmentShader);
FACET_EXTERN_FRAGMENT_STAGE(facet::shading::kTexturedFilteredGouraudVaryings,
                            facet::shading::TexturedFilteredGouraudFragmentShader);
FACET_EXTERN_FRAGMENT_STAGE(8, facet::shading::TexturedPhongFragmentShader);
