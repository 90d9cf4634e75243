// Polygon meshes in the representations the texts compare:
//
//   - the vertex list (PolygonMesh): shared positions and faces as lists of vertex indices of any
//     length, counter-clockwise seen from outside — what OBJ and PLY files hold and what
//     Catmull–Clark subdivides;
//   - the edge list (EdgeList): each edge once, as its two vertices, and each face as the edges
//     around it, so that an edge shared by two faces is drawn once;
//   - indexed triangle arrays (Mesh, mesh.hpp): what the pipeline draws.
//
// The half-edge structure (half_edge_mesh.hpp) adds the adjacency subdivision needs.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "facet/geom/mesh.hpp"

namespace facet::geom {

struct PolygonMesh {
  std::vector<glm::dvec3> positions;
  std::vector<std::vector<std::uint32_t>> faces;

  // Throws kInvalidArgument (naming the face) for a face of fewer than three vertices, an index
  // past the positions, a vertex twice in one face, or a non-finite position.
  void validate() const;
};

struct EdgeList {
  std::vector<glm::dvec3> positions;
  std::vector<std::array<std::uint32_t, 2>> edges;  // lower vertex index first
  std::vector<std::vector<std::uint32_t>> faces;    // edge indices, in the face's order
};

EdgeList edge_list(const PolygonMesh& mesh);

// Each face fanned from its first vertex: n − 2 triangles for n vertices. No normals.
Mesh triangulate(const PolygonMesh& mesh);

// The triangles of an indexed mesh as faces; with `weld`, vertices at exactly equal positions
// become one (a mesh split at seams for its normals or texture coordinates joins up again).
PolygonMesh polygon_mesh(const Mesh& mesh, bool weld = true);

}  // namespace facet::geom
