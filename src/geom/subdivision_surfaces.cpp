// Loop and Catmull–Clark subdivision (subdivision_surfaces.hpp).
#include "facet/geom/subdivision_surfaces.hpp"

#include <cmath>
#include <numbers>

#include "facet/core/error.hpp"

namespace facet::geom {
namespace {

using HE = HalfEdgeMesh;

void check_levels(int levels) {
  if (levels < 0 || levels > 8)
    throw_invalid_argument("subdivision levels", levels, "must be in [0, 8]");
}

double loop_beta(int n) {
  const double c = 0.375 + 0.25 * std::cos(2 * std::numbers::pi / n);
  return (0.625 - c * c) / n;
}

// The two neighbours of boundary vertex v along the boundary.
glm::dvec3 boundary_neighbour_sum(const HE& m, std::uint32_t v) {
  const std::uint32_t out = m.vertex_edge(v);  // the boundary half-edge leaving v
  const std::uint32_t in = m.half_edge(out).prev;
  return m.positions()[m.target(out)] + m.positions()[m.half_edge(in).origin];
}

PolygonMesh loop_once(const PolygonMesh& input) {
  const HE m(input);
  const std::vector<glm::dvec3>& p = m.positions();
  const auto nv = static_cast<std::uint32_t>(m.vertex_count());
  PolygonMesh out;
  out.positions.resize(nv + m.edge_count());
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (m.vertex_edge(v) == HE::kNone) {
      out.positions[v] = p[v];
    } else if (m.on_boundary(v)) {
      out.positions[v] = 0.75 * p[v] + 0.125 * boundary_neighbour_sum(m, v);
    } else {
      const std::vector<std::uint32_t> ring = m.neighbours(v);
      const int n = static_cast<int>(ring.size());
      const double beta = loop_beta(n);
      glm::dvec3 sum(0);
      for (std::uint32_t u : ring) sum += p[u];
      out.positions[v] = (1 - n * beta) * p[v] + beta * sum;
    }
  }
  for (std::uint32_t h = 0; h < m.half_edges().size(); ++h) {
    const HE::HalfEdge& e = m.half_edge(h);
    if (h > e.twin) continue;  // each edge once
    const glm::dvec3 a = p[e.origin], b = p[m.target(h)];
    glm::dvec3& q = out.positions[nv + e.edge];
    if (m.is_boundary_half_edge(h) || m.is_boundary_half_edge(e.twin)) {
      q = 0.5 * (a + b);
    } else {
      const glm::dvec3 c = p[m.half_edge(m.half_edge(h).prev).origin];
      const glm::dvec3 d = p[m.half_edge(m.half_edge(e.twin).prev).origin];
      q = 0.375 * (a + b) + 0.125 * (c + d);
    }
  }
  for (std::uint32_t f = 0; f < m.face_count(); ++f) {
    const std::vector<std::uint32_t> hs = m.face_half_edges(f);
    if (hs.size() != 3)
      throw Error(ErrorKind::kInvalidArgument,
                  str_cat("loop subdivision: face ", f, " has ", hs.size(), " vertices, not 3"));
    std::uint32_t v[3], e[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = m.half_edge(hs[static_cast<std::size_t>(k)]).origin;
      e[k] = nv + m.half_edge(hs[static_cast<std::size_t>(k)]).edge;  // from v[k] to v[k + 1]
    }
    out.faces.push_back({v[0], e[0], e[2]});
    out.faces.push_back({e[0], v[1], e[1]});
    out.faces.push_back({e[2], e[1], v[2]});
    out.faces.push_back({e[0], e[1], e[2]});
  }
  return out;
}

PolygonMesh catmull_clark_once(const PolygonMesh& input) {
  const HE m(input);
  const std::vector<glm::dvec3>& p = m.positions();
  const auto nv = static_cast<std::uint32_t>(m.vertex_count());
  const auto ne = static_cast<std::uint32_t>(m.edge_count());
  PolygonMesh out;
  out.positions.resize(nv + ne + m.face_count());
  const auto face_point = [&](std::uint32_t f) -> glm::dvec3& {
    return out.positions[nv + ne + f];
  };
  for (std::uint32_t f = 0; f < m.face_count(); ++f) {
    const std::vector<std::uint32_t> vs = m.face_vertices(f);
    glm::dvec3 sum(0);
    for (std::uint32_t v : vs) sum += p[v];
    face_point(f) = sum / static_cast<double>(vs.size());
  }
  for (std::uint32_t h = 0; h < m.half_edges().size(); ++h) {
    const HE::HalfEdge& e = m.half_edge(h);
    if (h > e.twin) continue;
    const glm::dvec3 a = p[e.origin], b = p[m.target(h)];
    const std::uint32_t f0 = e.face, f1 = m.half_edge(e.twin).face;
    out.positions[nv + e.edge] = f0 == HE::kNone || f1 == HE::kNone
                                     ? 0.5 * (a + b)
                                     : 0.25 * (a + b + face_point(f0) + face_point(f1));
  }
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (m.vertex_edge(v) == HE::kNone) {
      out.positions[v] = p[v];
    } else if (m.on_boundary(v)) {
      out.positions[v] = 0.75 * p[v] + 0.125 * boundary_neighbour_sum(m, v);
    } else {
      const std::vector<std::uint32_t> around = m.outgoing(v);
      const double n = static_cast<double>(around.size());
      glm::dvec3 q(0), r(0);
      for (std::uint32_t h : around) {
        q += face_point(m.half_edge(h).face);
        r += 0.5 * (p[v] + p[m.target(h)]);
      }
      out.positions[v] = (q / n + 2.0 * r / n + (n - 3) * p[v]) / n;
    }
  }
  for (std::uint32_t f = 0; f < m.face_count(); ++f) {
    const std::vector<std::uint32_t> hs = m.face_half_edges(f);
    for (std::size_t k = 0; k < hs.size(); ++k) {
      const std::uint32_t h = hs[k], before = hs[(k + hs.size() - 1) % hs.size()];
      out.faces.push_back({m.half_edge(h).origin, nv + m.half_edge(h).edge, nv + ne + f,
                           nv + m.half_edge(before).edge});
    }
  }
  return out;
}

}  // namespace

PolygonMesh loop_subdivide(const PolygonMesh& mesh, int levels) {
  check_levels(levels);
  PolygonMesh m = mesh;
  m.validate();
  for (int i = 0; i < levels; ++i) m = loop_once(m);
  return m;
}

PolygonMesh catmull_clark_subdivide(const PolygonMesh& mesh, int levels) {
  check_levels(levels);
  PolygonMesh m = mesh;
  m.validate();
  for (int i = 0; i < levels; ++i) m = catmull_clark_once(m);
  return m;
}

glm::dvec3 loop_limit_position(const HalfEdgeMesh& m, std::uint32_t v) {
  const std::vector<std::uint32_t> ring = m.neighbours(v);
  const int n = static_cast<int>(ring.size());
  const double chi = 1 / (3 / (8 * loop_beta(n)) + n);
  glm::dvec3 sum(0);
  for (std::uint32_t u : ring) sum += m.positions()[u];
  return (1 - n * chi) * m.positions()[v] + chi * sum;
}

glm::dvec3 catmull_clark_limit_position(const HalfEdgeMesh& m, std::uint32_t v) {
  const std::vector<std::uint32_t> around = m.outgoing(v);
  const double n = static_cast<double>(around.size());
  glm::dvec3 edges(0), diagonals(0);
  for (std::uint32_t h : around) {
    edges += m.positions()[m.target(h)];
    // The quad's corner opposite v: two steps on from h.
    diagonals += m.positions()[m.target(m.half_edge(h).next)];
  }
  return (n * n * m.positions()[v] + 4.0 * edges + diagonals) / (n * (n + 5));
}

}  // namespace facet::geom
