// The half-edge structure: every edge is two half-edges, one along each side, each knowing its
// origin vertex, its twin on the other side, the next and previous half-edges around its face,
// and its face. A boundary edge's outer half-edge has no face (kNone); these run around the holes,
// so every vertex's outgoing half-edges are reached by turning about it with twin(prev(h)) —
// which is what subdivision needs: one-rings, valences, the faces about a vertex, the two faces
// of an edge, and which vertices and edges lie on a boundary.
//
// Built from a PolygonMesh whose faces agree in orientation and meet as a manifold: an edge used
// twice in the same direction or by more than two faces, or a vertex where two separate fans of
// faces touch, is rejected.
#pragma once

#include <cstdint>
#include <vector>

#include "facet/geom/polygon_mesh.hpp"

namespace facet::geom {

class HalfEdgeMesh {
 public:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};

  struct HalfEdge {
    std::uint32_t origin = kNone, twin = kNone, next = kNone, prev = kNone, face = kNone;
    std::uint32_t edge = kNone;  // the undirected edge, shared with the twin
  };

  // Throws kInvalidArgument as PolygonMesh::validate does, and for the non-manifold cases above.
  explicit HalfEdgeMesh(const PolygonMesh& mesh);

  std::size_t vertex_count() const noexcept { return positions_.size(); }
  std::size_t face_count() const noexcept { return face_edge_.size(); }
  std::size_t edge_count() const noexcept { return edge_count_; }
  const std::vector<glm::dvec3>& positions() const noexcept { return positions_; }
  const std::vector<HalfEdge>& half_edges() const noexcept { return half_edges_; }
  const HalfEdge& half_edge(std::uint32_t h) const { return half_edges_[h]; }
  std::uint32_t target(std::uint32_t h) const { return half_edges_[half_edges_[h].next].origin; }
  bool is_boundary_half_edge(std::uint32_t h) const { return half_edges_[h].face == kNone; }

  // One half-edge leaving v (for a boundary vertex, the boundary one); kNone for a vertex no face
  // uses.
  std::uint32_t vertex_edge(std::uint32_t v) const { return vertex_edge_[v]; }
  std::uint32_t face_edge(std::uint32_t f) const { return face_edge_[f]; }

  // The half-edges leaving v, turning about it; for a boundary vertex starting with the boundary
  // one.
  std::vector<std::uint32_t> outgoing(std::uint32_t v) const;
  int valence(std::uint32_t v) const { return static_cast<int>(outgoing(v).size()); }
  bool on_boundary(std::uint32_t v) const;
  // The vertices joined to v by an edge, in turning order.
  std::vector<std::uint32_t> neighbours(std::uint32_t v) const;
  std::vector<std::uint32_t> face_vertices(std::uint32_t f) const;
  // The half-edges of face f from face_edge(f) on.
  std::vector<std::uint32_t> face_half_edges(std::uint32_t f) const;

  PolygonMesh to_polygon_mesh() const;

 private:
  std::vector<glm::dvec3> positions_;
  std::vector<HalfEdge> half_edges_;
  std::vector<std::uint32_t> vertex_edge_, face_edge_;
  std::size_t edge_count_ = 0;
};

}  // namespace facet::geom
