// Subdivision surfaces on the half-edge structure.
//
// Loop (triangle meshes): every triangle splits into four at new edge vertices,
//   edge vertex   ⅜(a + b) + ⅛(c + d), a, b the edge's ends and c, d the opposite corners
//                 (on a boundary, ½(a + b));
//   old vertex    (1 − nβ)·v + β·Σ neighbours, β = (1/n)(⅝ − (⅜ + ¼ cos(2π/n))²) for valence n
//                 (on a boundary, ¾v + ⅛(b₀ + b₁) with its two boundary neighbours);
// the limit of a vertex is (1 − nχ)·v + χ·Σ neighbours, χ = 1/(3/(8β) + n).
//
// Catmull–Clark (any polygons; every face becomes quads):
//   face point    the average of the face's vertices;
//   edge point    (a + b + f₀ + f₁)/4 with the two faces' points (on a boundary, ½(a + b));
//   old vertex    (Q + 2R + (n − 3)S)/n: Q the average of the surrounding face points, R of the
//                 midpoints of the n edges, S the vertex (on a boundary, ¾S + ⅛(b₀ + b₁));
// on a quad mesh the limit of a vertex is (n²·v + 4·Σ edge neighbours + Σ diagonal
// neighbours)/(n(n + 5)).
#pragma once

#include <glm/vec3.hpp>

#include "facet/geom/half_edge_mesh.hpp"
#include "facet/geom/polygon_mesh.hpp"

namespace facet::geom {

// `levels` in [0, 8]; the result has the old vertices first (moved), then one per edge, then (for
// Catmull–Clark) one per face. Loop throws kInvalidArgument for a face that is not a triangle;
// both throw as HalfEdgeMesh does for a non-manifold mesh.
PolygonMesh loop_subdivide(const PolygonMesh& mesh, int levels = 1);
PolygonMesh catmull_clark_subdivide(const PolygonMesh& mesh, int levels = 1);

// Where vertex v goes in the limit. Loop: v interior, on a triangle mesh. Catmull–Clark: v
// interior, every face about it a quad (true of every vertex after one level).
glm::dvec3 loop_limit_position(const HalfEdgeMesh& mesh, std::uint32_t v);
glm::dvec3 catmull_clark_limit_position(const HalfEdgeMesh& mesh, std::uint32_t v);

}  // namespace facet::geom
