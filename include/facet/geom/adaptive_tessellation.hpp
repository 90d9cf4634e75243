// Adaptive tessellation of Bezier patches to a distance tolerance, without cracks.
//
// A Bezier curve of degree d cut into N equal parameter steps stays within
// d(d − 1)·max|Δ²P| / (8N²) of its polyline (Δ²P the control points' second differences), so
// N = ⌈√(d(d − 1)·max|Δ²P| / (8·tolerance))⌉ steps suffice. Each patch gets such a count for each
// of its four boundary curves, from that curve's control points alone, and counts nu, nv for its
// interior from the worst row and column of its net (and its twist); neighbouring patches that
// share a boundary curve therefore cut it alike, and its vertices are computed from the curve in
// one canonical direction, so they agree bit for bit. Where a boundary's count is below the
// interior's, a strip of triangles stitches the boundary's vertices to the interior grid's outer
// row. Flat patches become two triangles; curved ones as many as their curvature needs.
#pragma once

#include <span>

#include "facet/geom/bezier_patch.hpp"
#include "facet/geom/mesh.hpp"

namespace facet::geom {

// How many equal steps keep a Bezier curve within `tolerance` of its polyline (1 to 256).
int flatness_steps(std::span<const glm::dvec3> points, double tolerance);

// The patches within `tolerance` (> 0) of their triangles, each patch's counts capped at 256;
// normals and (u, v) texture coordinates as `tessellate` gives them. Throws kInvalidArgument for
// a bad tolerance or patch.
Mesh tessellate_adaptive(std::span<const BezierPatch> patches, double tolerance);

}  // namespace facet::geom
