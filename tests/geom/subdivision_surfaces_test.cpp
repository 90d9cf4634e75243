// Mesh representations, the half-edge structure and subdivision surfaces: counts (V, E, F after
// a level), valences, the exact first-level positions on the regular tetrahedron and the cube,
// convergence to the limit positions, growing smoothness, boundaries, and the non-manifold meshes
// the half-edge structure must refuse.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/builtin_meshes.hpp"
#include "facet/geom/half_edge_mesh.hpp"
#include "facet/geom/polygon_mesh.hpp"
#include "facet/geom/quadric_meshes.hpp"
#include "facet/geom/sphere_subdivision.hpp"
#include "facet/geom/subdivision_surfaces.hpp"

namespace facet::geom {
namespace {

PolygonMesh cube() {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1});
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

// The texts' regular tetrahedron about the origin, in doubles (the sphere's is in floats).
PolygonMesh tetrahedron() {
  PolygonMesh m = polygon_mesh(subdivided_sphere(BasePolyhedron::kTetrahedron, 0));
  const double s2 = std::sqrt(2.0), s6 = std::sqrt(6.0);
  m.positions = {{0, 0, 1},
                 {0, 2 * s2 / 3, -1.0 / 3},
                 {-s6 / 3, -s2 / 3, -1.0 / 3},
                 {s6 / 3, -s2 / 3, -1.0 / 3}};
  return m;
}

glm::dvec3 face_normal(const PolygonMesh& m, const std::vector<std::uint32_t>& f) {
  // Newell's normal, good for any planar or nearly planar polygon.
  glm::dvec3 n(0);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const glm::dvec3 a = m.positions[f[k]], b = m.positions[f[(k + 1) % f.size()]];
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return glm::normalize(n);
}

// The largest angle (degrees) between the normals of two faces that share an edge.
double sharpest_edge(const PolygonMesh& m) {
  const HalfEdgeMesh he(m);
  double worst = 0;
  for (const HalfEdgeMesh::HalfEdge& h : he.half_edges()) {
    const std::uint32_t g = he.half_edge(h.twin).face;
    if (h.face == HalfEdgeMesh::kNone || g == HalfEdgeMesh::kNone) continue;
    const double c = glm::dot(face_normal(m, m.faces[h.face]), face_normal(m, m.faces[g]));
    worst = std::max(worst, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / std::numbers::pi);
  }
  return worst;
}

// Every face's normal points away from the origin (for shapes about it).
void expect_outward(const PolygonMesh& m) {
  for (const std::vector<std::uint32_t>& f : m.faces) {
    glm::dvec3 c(0);
    for (std::uint32_t v : f) c += m.positions[v];
    EXPECT_GT(glm::dot(face_normal(m, f), c), 0);
  }
}

TEST(PolygonMesh, RepresentationsAgree) {
  const PolygonMesh c = cube();
  const EdgeList e = edge_list(c);
  EXPECT_EQ(e.edges.size(), 12u);
  ASSERT_EQ(e.faces.size(), 6u);
  for (std::size_t f = 0; f < 6; ++f) {
    ASSERT_EQ(e.faces[f].size(), 4u);
    // Face f's k-th edge joins its k-th and (k + 1)-th vertices.
    for (std::size_t k = 0; k < 4; ++k) {
      const auto [a, b] = e.edges[e.faces[f][k]];
      const std::uint32_t p = c.faces[f][k], q = c.faces[f][(k + 1) % 4];
      EXPECT_EQ(a, std::min(p, q));
      EXPECT_EQ(b, std::max(p, q));
    }
  }
  const Mesh t = triangulate(c);
  EXPECT_EQ(t.triangle_count(), 12u);
  expect_outward(c);
  // Welding: the GLU sphere's seam and pole vertices join, leaving a closed mesh.
  const PolygonMesh sphere = polygon_mesh(quadric_sphere(1, 12, 6));
  EXPECT_EQ(sphere.positions.size(), 12u * 5 + 2);
  const HalfEdgeMesh he(sphere);
  for (std::uint32_t v = 0; v < he.vertex_count(); ++v) EXPECT_FALSE(he.on_boundary(v));
  EXPECT_EQ(he.vertex_count() - he.edge_count() + he.face_count(), 2u);
  EXPECT_EQ(polygon_mesh(quadric_sphere(1, 12, 6), false).positions.size(), 13u * 7);
  PolygonMesh bad = c;
  bad.faces[2] = {0, 1};
  EXPECT_THROW(bad.validate(), Error);
  bad.faces[2] = {0, 1, 1};
  EXPECT_THROW(bad.validate(), Error);
  bad.faces[2] = {0, 1, 8};
  EXPECT_THROW(bad.validate(), Error);
}

TEST(HalfEdgeMesh, AdjacencyOfClosedAndOpenMeshes) {
  const HalfEdgeMesh t(tetrahedron());
  EXPECT_EQ(t.vertex_count(), 4u);
  EXPECT_EQ(t.edge_count(), 6u);
  EXPECT_EQ(t.face_count(), 4u);
  EXPECT_EQ(t.half_edges().size(), 12u);
  for (std::uint32_t v = 0; v < 4; ++v) {
    EXPECT_EQ(t.valence(v), 3);
    EXPECT_FALSE(t.on_boundary(v));
    std::vector<std::uint32_t> ring = t.neighbours(v);
    std::sort(ring.begin(), ring.end());
    std::vector<std::uint32_t> others;
    for (std::uint32_t u = 0; u < 4; ++u)
      if (u != v) others.push_back(u);
    EXPECT_EQ(ring, others);
  }
  for (std::uint32_t h = 0; h < t.half_edges().size(); ++h) {
    const HalfEdgeMesh::HalfEdge& e = t.half_edge(h);
    EXPECT_EQ(t.half_edge(e.twin).twin, h);
    EXPECT_EQ(t.half_edge(e.next).prev, h);
    EXPECT_EQ(t.half_edge(e.twin).origin, t.target(h));
    EXPECT_EQ(t.half_edge(e.twin).edge, e.edge);
  }
  // One quad: four boundary vertices of valence 2, a boundary loop running the other way.
  PolygonMesh quad;
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.faces = {{0, 1, 2, 3}};
  const HalfEdgeMesh q(quad);
  EXPECT_EQ(q.edge_count(), 4u);
  for (std::uint32_t v = 0; v < 4; ++v) {
    EXPECT_TRUE(q.on_boundary(v));
    EXPECT_EQ(q.valence(v), 2);
  }
  const std::uint32_t b = q.vertex_edge(0);
  EXPECT_TRUE(q.is_boundary_half_edge(b));
  EXPECT_EQ(q.target(b), 3u);  // the outer loop goes 0 → 3 → 2 → 1
  EXPECT_EQ(q.to_polygon_mesh().faces, quad.faces);
}

TEST(HalfEdgeMesh, RejectsNonManifoldMeshes) {
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}};
  m.faces = {{0, 1, 2}, {0, 1, 3}};  // disagreeing orientation
  EXPECT_THROW(HalfEdgeMesh{m}, Error);
  m.faces = {{0, 1, 2}, {1, 0, 3}, {1, 0, 4}};  // three faces on one edge
  EXPECT_THROW(HalfEdgeMesh{m}, Error);
  m.faces = {{0, 1, 2}, {0, 4, 5}};  // a bow tie: two fans touching at vertex 0
  try {
    HalfEdgeMesh{m};
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 0"), std::string::npos) << e.what();
  }
}

TEST(LoopSubdivision, TetrahedronCountsValencesAndExactFirstLevel) {
  const PolygonMesh t = tetrahedron();
  const PolygonMesh s = loop_subdivide(t, 1);
  const HalfEdgeMesh he(s);
  // V' = V + E, F' = 4F, E' = 2E + 3F.
  EXPECT_EQ(he.vertex_count(), 4u + 6);
  EXPECT_EQ(he.face_count(), 16u);
  EXPECT_EQ(he.edge_count(), 2u * 6 + 3 * 4);
  for (std::uint32_t v = 0; v < 4; ++v) EXPECT_EQ(he.valence(v), 3);   // old vertices keep theirs
  for (std::uint32_t v = 4; v < 10; ++v) EXPECT_EQ(he.valence(v), 6);  // new ones are regular
  // About the centre, Σ of the four corners is 0, so β = 3/16 gives v/4 and the edge rule
  // ⅜(a + b) + ⅛(c + d) gives (a + b)/4.
  for (std::uint32_t v = 0; v < 4; ++v)
    EXPECT_LT(glm::length(s.positions[v] - t.positions[v] / 4.0), 1e-15);
  ASSERT_LT(glm::length(t.positions[0] + t.positions[1] + t.positions[2] + t.positions[3]), 1e-15);
  const HalfEdgeMesh original(t);
  for (const HalfEdgeMesh::HalfEdge& h : original.half_edges()) {
    const glm::dvec3 expected =
        (t.positions[h.origin] + t.positions[original.target(static_cast<std::uint32_t>(
                                     &h - original.half_edges().data()))]) /
        4.0;
    EXPECT_LT(glm::length(s.positions[4 + h.edge] - expected), 1e-15);
  }
  expect_outward(s);
  EXPECT_THROW(loop_subdivide(cube()), Error);
}

TEST(LoopSubdivision, ConvergesToASmoothLimit) {
  const PolygonMesh t = tetrahedron();
  const HalfEdgeMesh original(t);
  std::vector<glm::dvec3> limit;
  for (std::uint32_t v = 0; v < 4; ++v) limit.push_back(loop_limit_position(original, v));
  double previous_gap = 1e9, previous_angle = 180;
  for (int level = 1; level <= 6; ++level) {
    const PolygonMesh s = loop_subdivide(t, level);
    // The corner vertices approach their limit points geometrically.
    double gap = 0;
    for (std::uint32_t v = 0; v < 4; ++v)
      gap = std::max(gap, glm::length(s.positions[v] - limit[v]));
    EXPECT_LT(gap, previous_gap / 2) << level;
    previous_gap = gap;
    // And the surface gets smoother: the sharpest crease between neighbouring faces shrinks.
    const double angle = sharpest_edge(s);
    EXPECT_LT(angle, previous_angle) << level;
    previous_angle = angle;
    // The limit mask gives the same point from any level.
    const HalfEdgeMesh he(s);
    for (std::uint32_t v = 0; v < 4; ++v)
      EXPECT_LT(glm::length(loop_limit_position(he, v) - limit[v]), 1e-12);
  }
  EXPECT_LT(previous_gap, 1e-3);
  EXPECT_LT(previous_angle, 10);
}

TEST(CatmullClark, CubeCountsExactFirstLevelAndLimit) {
  const PolygonMesh c = cube();
  const PolygonMesh s = catmull_clark_subdivide(c, 1);
  EXPECT_EQ(s.positions.size(), 8u + 12 + 6);
  EXPECT_EQ(s.faces.size(), 24u);
  for (const auto& f : s.faces) EXPECT_EQ(f.size(), 4u);
  // Corner (1, 1, 1): Q = (⅓, ⅓, ⅓), R = (⅔, ⅔, ⅔), n = 3: (Q + 2R)/3 = (5/9, 5/9, 5/9).
  EXPECT_LT(glm::length(s.positions[7] - glm::dvec3(5.0 / 9)), 1e-15);
  // Face points are the face centres; an edge point averages the ends and the two face points.
  EXPECT_LT(glm::length(s.positions[8 + 12 + 0] - glm::dvec3(0, 0, -1)), 1e-15);
  const HalfEdgeMesh he(s);
  for (std::uint32_t v = 0; v < 8; ++v) EXPECT_EQ(he.valence(v), 3);
  for (std::uint32_t v = 8; v < 26; ++v) EXPECT_EQ(he.valence(v), 4);
  for (std::uint32_t v = 8; v < 20; ++v) {
    // Edge points of the cube sit at (¾, ¾, 0) and its images.
    const glm::dvec3 p = glm::abs(s.positions[v]);
    EXPECT_NEAR(p.x + p.y + p.z, 1.5, 1e-15);
  }
  expect_outward(s);
  std::vector<glm::dvec3> limit;
  for (std::uint32_t v = 0; v < 26; ++v) limit.push_back(catmull_clark_limit_position(he, v));
  double previous_gap = 1e9;
  for (int level = 2; level <= 6; ++level) {
    const PolygonMesh r = catmull_clark_subdivide(c, level);
    double gap = 0;
    for (std::uint32_t v = 0; v < 26; ++v)
      gap = std::max(gap, glm::length(r.positions[v] - limit[v]));
    EXPECT_LT(gap, previous_gap / 2) << level;
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-3);
  EXPECT_LT(sharpest_edge(catmull_clark_subdivide(c, 4)), 8);
  // The limit of the corner stays on the diagonal, by symmetry.
  EXPECT_NEAR(limit[7].x, limit[7].y, 1e-15);
  EXPECT_NEAR(limit[7].x, limit[7].z, 1e-15);
}

TEST(CatmullClark, BoundariesAndMixedFaces) {
  // A planar open mesh of a quad and a triangle: stays planar, boundary rules keep it bounded by
  // the original hull.
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {3, 1, 0}};
  m.faces = {{0, 1, 2, 3}, {1, 4, 2}};
  const PolygonMesh s = catmull_clark_subdivide(m, 3);
  EXPECT_EQ(s.faces.size(), (4u + 3) * 16);
  for (const glm::dvec3& p : s.positions) {
    EXPECT_EQ(p.z, 0);
    EXPECT_GE(p.x, -1e-12);
    EXPECT_LE(p.x, 3 + 1e-12);
  }
  // Corner 0 on the boundary: ¾·(0, 0) + ⅛·((1, 0) + (0, 1)) after one level.
  EXPECT_LT(glm::length(catmull_clark_subdivide(m, 1).positions[0] - glm::dvec3(0.25, 0.25, 0)),
            1e-15);
  EXPECT_THROW(catmull_clark_subdivide(m, 9), Error);
  // Loop on an open triangle fan keeps its boundary vertices on the boundary rule too.
  const PolygonMesh fan = polygon_mesh(quadric_disk(0, 1, 6, 1));
  const PolygonMesh l = loop_subdivide(fan, 2);
  for (const glm::dvec3& p : l.positions) EXPECT_LE(glm::length(p), 1 + 1e-12);
}

}  // namespace
}  // namespace facet::geom
