// The vertices of one glBegin/glEnd, gathered as compact arrays, the way Mesa's vbo module
// gathers them: every vertex's position, and of each other attribute only what varies within the
// primitive. An attribute varies from the first change to it after the primitive's first vertex:
// from then on each vertex carries its own value, and the vertices before it are given the value
// they were made with (unchanged until then). The attributes that never vary are, for every
// vertex, the current values at glEnd. A primitive of positions and colours so stores 32 bytes
// a vertex, not a whole FixedVertex (some 140 bytes: 100,000 triangles wrote and read back 40 MB
// a frame); VertexSource reads the arrays in place.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/gl/attribute_groups.hpp"
#include "facet/gl/fixed_vertex.hpp"
#include "facet/gl/limits.hpp"

namespace facet::gl {

// The attributes of a vertex besides its position, as bits of ImmediateVertices::varying()
// (texture unit u's coordinates: bit kTexCoord + u).
enum ImmediateAttribute : int {
  kColor,
  kSecondaryColor,
  kNormal,
  kFogCoord,
  kEdgeFlag,
  kMaterial,  // which of the draw's materials lights the vertex (FixedVertex::material)
  kTexCoord,
};

// The attributes whose values in `v` differ from the current ones, as ImmediateAttribute bits
// (the material aside: a vertex's material is an index, not a value).
unsigned differing_attributes(const FixedVertex& v, const CurrentGroup& current) noexcept;

class ImmediateVertices {
 public:
  std::size_t size() const noexcept { return positions_.size(); }
  unsigned varying() const noexcept { return varying_; }
  // Empties the arrays, keeping their memory for the next primitive.
  void clear() noexcept;

  // Before attribute `a` changes from `current` (with `material` the index vertices take now):
  // where vertices exist and it does not vary yet, it varies from here on.
  void changes(int a, const CurrentGroup& current, std::uint16_t material) {
    if ((varying_ >> a & 1) == 0 && size() != 0) vary(a, current, material);
  }

  // A vertex at `position` with the current attributes.
  void add(const glm::vec4& position, const CurrentGroup& current, std::uint16_t material) {
    positions_.push_back(position);
    if (varying_ != 0) add_varying(current, material);
  }
  // A vertex at `position` with attributes of its own (an evaluator's; `material` as above):
  // those that differ from `current` vary from here on.
  void add(const FixedVertex& v, const glm::vec4& position, const CurrentGroup& current,
           std::uint16_t material);

  // The arrays: positions; each other attribute's values, one per vertex where it varies and
  // empty where it does not.
  const std::vector<glm::vec4>& positions() const noexcept { return positions_; }
  const std::vector<glm::vec4>& colors() const noexcept { return colors_; }
  const std::vector<glm::vec4>& secondary_colors() const noexcept { return secondary_colors_; }
  const std::vector<glm::vec3>& normals() const noexcept { return normals_; }
  const std::vector<float>& fog_coords() const noexcept { return fog_coords_; }
  const std::vector<std::uint8_t>& edge_flags() const noexcept { return edge_flags_; }
  const std::vector<std::uint16_t>& materials() const noexcept { return materials_; }
  const std::vector<glm::vec4>& tex_coords(int unit) const noexcept {
    return tex_coords_[static_cast<std::size_t>(unit)];
  }

 private:
  // Attribute a varies: its array filled for the vertices so far with the values from `current`.
  void vary(int a, const CurrentGroup& current, std::uint16_t material);

  // Each varying attribute's value for the vertex just added, from `c` (the current values or a
  // FixedVertex: the members are named alike).
  template <typename Values>
  void add_varying(const Values& c, std::uint16_t material) {
    const unsigned v = varying_;
    if (v & 1u << kColor) colors_.push_back(c.color);
    if (v & 1u << kSecondaryColor) secondary_colors_.push_back(c.secondary_color);
    if (v & 1u << kNormal) normals_.push_back(c.normal);
    if (v & 1u << kFogCoord) fog_coords_.push_back(c.fog_coord);
    if (v & 1u << kEdgeFlag) edge_flags_.push_back(c.edge_flag);
    if (v & 1u << kMaterial) materials_.push_back(material);
    for (unsigned units = v >> kTexCoord, u = 0; units != 0; units >>= 1, ++u) {
      if (units & 1) tex_coords_[u].push_back(c.tex_coords[u]);
    }
  }

  unsigned varying_ = 0;
  std::vector<glm::vec4> positions_, colors_, secondary_colors_;
  std::vector<glm::vec3> normals_;
  std::vector<float> fog_coords_;
  std::vector<std::uint8_t> edge_flags_;
  std::vector<std::uint16_t> materials_;
  std::array<std::vector<glm::vec4>, kMaxTextureUnits> tex_coords_;
};

}  // namespace facet::gl
