// Mesh — an indexed triangle mesh: positions, optional per-vertex colours, normals and texture
// coordinates, and three indices per triangle.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::geom {

struct Bounds3 {
  glm::vec3 min{0}, max{0};
};

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec4> colors;     // empty, or one per position
  std::vector<glm::vec3> normals;    // empty, or one per position
  std::vector<glm::vec2> texcoords;  // empty, or one per position
  std::vector<std::uint32_t> indices;

  std::size_t triangle_count() const noexcept { return indices.size() / 3; }
  // Throws kInvalidArgument (naming what) for attribute arrays of the wrong length, an index count
  // that is not a multiple of 3, an index past the positions, or a non-finite coordinate.
  void validate() const;
  // The box around the positions; all zero for an empty mesh.
  Bounds3 bounds() const noexcept;
};

}  // namespace facet::geom
