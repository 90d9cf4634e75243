// Tessellation of polygons in the plane: contours that may cross themselves and each other,
// with holes and islands, filled under a winding rule — what GLU's tessellator does (GLU 1.3 §5).
// The steps are the classic ones:
//
//   1. the arrangement: vertices at the same position are one vertex, and the contours' edges
//      are split wherever they cross or touch, so that edges meet only at their ends; each edge
//      of the planar graph that results carries its winding change, the number of contour edges
//      running along it one way less those running the other way (edges where these cancel
//      separate nothing and are dropped);
//   2. the faces: around each vertex the edges are sorted by angle, which links every half-edge
//      to the next one around the face on its left; one face of each connected part of the graph
//      gets its winding number from a ray to +x, and the rest follow, since crossing an edge
//      changes the winding number by the edge's winding change;
//   3. the region: the faces the rule calls inside; the half-edges with inside on their left and
//      outside on their right are its boundary, linked into closed loops — outer loops run
//      counter-clockwise, the loops around holes clockwise;
//   4. the triangles: each hole is joined to the loop around it by a bridge from its rightmost
//      vertex (Eberly's construction), and the single loop that results is cut into triangles
//      by clipping ears.
//
// No vertex is made except where edges cross; a triangle edge on the region's boundary is marked
// (GL's edge flags). Ear clipping is quadratic in a loop's size: fine for the hundreds of
// vertices of drawn polygons and glyphs, slow beyond tens of thousands.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

namespace facet::geom {

// Which winding numbers are inside (GLU_TESS_WINDING_*).
enum class WindingRule { kOdd, kNonZero, kPositive, kNegative, kAbsGeqTwo };
bool winding_inside(WindingRule rule, int winding) noexcept;

// A vertex made where two edges cross: its position, and the ends of the two input edges that
// cross there (vertex indices) with weights, summing to 1, that blend the ends into the position
// (and blend any attribute the same way).
struct CrossingVertex {
  glm::dvec2 position;
  std::array<int, 4> sources;
  std::array<double, 4> weights;
};

struct PolygonTessellation {
  // The vertices the tessellation made, numbered on from the input's: n, n + 1, ...
  std::vector<CrossingVertex> crossings;
  // Counter-clockwise triangles of vertex indices; edge k (corner k to corner k + 1) lies on the
  // region's boundary when boundary_edges[t][k].
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<bool, 3>> boundary_edges;
  // The region's boundary as closed loops of vertex indices: outer loops counter-clockwise,
  // holes clockwise.
  std::vector<std::vector<int>> contours;
};

// `contour_sizes` splits `points` into closed contours, in order. Of several vertices at one
// position, the first is the one the output names. Throws kInvalidArgument for a non-finite
// point, or sizes that are negative or do not add up to the number of points.
PolygonTessellation tessellate_polygon(std::span<const glm::dvec2> points,
                                       std::span<const int> contour_sizes, WindingRule rule);

}  // namespace facet::geom
