// The half-edge structure (half_edge_mesh.hpp).
#include "facet/geom/half_edge_mesh.hpp"

#include <map>

#include "facet/core/error.hpp"

namespace facet::geom {
namespace {

[[noreturn]] void non_manifold(const std::string& why) {
  throw Error(ErrorKind::kInvalidArgument, "half-edge mesh: " + why);
}

}  // namespace

HalfEdgeMesh::HalfEdgeMesh(const PolygonMesh& mesh) : positions_(mesh.positions) {
  mesh.validate();
  vertex_edge_.assign(positions_.size(), kNone);
  // The faces' half-edges, each directed edge at most once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> directed;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const std::vector<std::uint32_t>& face = mesh.faces[f];
    const auto first = static_cast<std::uint32_t>(half_edges_.size());
    const auto n = static_cast<std::uint32_t>(face.size());
    face_edge_.push_back(first);
    for (std::uint32_t k = 0; k < n; ++k) {
      HalfEdge h;
      h.origin = face[k];
      h.face = static_cast<std::uint32_t>(f);
      h.next = first + (k + 1) % n;
      h.prev = first + (k + n - 1) % n;
      const std::uint32_t a = face[k], b = face[(k + 1) % n];
      if (!directed.try_emplace({a, b}, first + k).second)
        non_manifold(str_cat("the edge ", a, "–", b, " is used twice in the same direction (face ",
                             f, "): the faces disagree in orientation or more than two meet"));
      half_edges_.push_back(h);
    }
  }
  // Twins: the opposite direction, or a new boundary half-edge.
  const auto interior = static_cast<std::uint32_t>(half_edges_.size());
  for (std::uint32_t h = 0; h < interior; ++h) {
    if (half_edges_[h].twin != kNone) continue;
    const std::uint32_t a = half_edges_[h].origin, b = half_edges_[half_edges_[h].next].origin;
    const auto it = directed.find({b, a});
    std::uint32_t t;
    if (it != directed.end()) {
      t = it->second;
    } else {
      t = static_cast<std::uint32_t>(half_edges_.size());
      HalfEdge boundary;
      boundary.origin = b;
      half_edges_.push_back(boundary);
    }
    half_edges_[h].twin = t;
    half_edges_[t].twin = h;
    half_edges_[h].edge = half_edges_[t].edge = static_cast<std::uint32_t>(edge_count_++);
  }
  // Boundary loops: a boundary half-edge a → b continues with the one leaving b.
  std::vector<std::uint32_t> boundary_out(positions_.size(), kNone);
  for (auto h = interior; h < half_edges_.size(); ++h) {
    std::uint32_t& out = boundary_out[half_edges_[h].origin];
    if (out != kNone)
      non_manifold(str_cat("separate fans of faces meet at vertex ", half_edges_[h].origin));
    out = h;
  }
  for (auto h = interior; h < half_edges_.size(); ++h) {
    const std::uint32_t b = half_edges_[half_edges_[h].twin].origin;
    const std::uint32_t next = boundary_out[b];
    half_edges_[h].next = next;
    half_edges_[next].prev = h;
  }
  for (std::uint32_t h = 0; h < half_edges_.size(); ++h) {
    std::uint32_t& e = vertex_edge_[half_edges_[h].origin];
    if (e == kNone || is_boundary_half_edge(h)) e = h;
  }
  // Every outgoing half-edge of a vertex must be reachable by turning about it; otherwise fans
  // meet at it without sharing an edge (the interior case of a non-manifold vertex).
  std::vector<int> out_degree(positions_.size(), 0);
  for (const HalfEdge& h : half_edges_) ++out_degree[h.origin];
  for (std::uint32_t v = 0; v < positions_.size(); ++v) {
    if (vertex_edge_[v] != kNone && valence(v) != out_degree[v])
      non_manifold(str_cat("separate fans of faces meet at vertex ", v));
  }
}

std::vector<std::uint32_t> HalfEdgeMesh::outgoing(std::uint32_t v) const {
  std::vector<std::uint32_t> out;
  const std::uint32_t start = vertex_edge_[v];
  if (start == kNone) return out;
  std::uint32_t h = start;
  do {
    out.push_back(h);
    h = half_edges_[half_edges_[h].prev].twin;
  } while (h != start && out.size() <= half_edges_.size());
  return out;
}

bool HalfEdgeMesh::on_boundary(std::uint32_t v) const {
  const std::uint32_t h = vertex_edge_[v];
  return h != kNone && is_boundary_half_edge(h);
}

std::vector<std::uint32_t> HalfEdgeMesh::neighbours(std::uint32_t v) const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t h : outgoing(v)) out.push_back(target(h));
  return out;
}

std::vector<std::uint32_t> HalfEdgeMesh::face_half_edges(std::uint32_t f) const {
  std::vector<std::uint32_t> out;
  std::uint32_t h = face_edge_[f];
  do {
    out.push_back(h);
    h = half_edges_[h].next;
  } while (h != face_edge_[f]);
  return out;
}

std::vector<std::uint32_t> HalfEdgeMesh::face_vertices(std::uint32_t f) const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t h : face_half_edges(f)) out.push_back(half_edges_[h].origin);
  return out;
}

PolygonMesh HalfEdgeMesh::to_polygon_mesh() const {
  PolygonMesh out;
  out.positions = positions_;
  for (std::uint32_t f = 0; f < face_count(); ++f) out.faces.push_back(face_vertices(f));
  return out;
}

}  // namespace facet::geom
