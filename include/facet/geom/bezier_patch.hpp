// Tensor-product Bezier patches of degree (m, n): (m + 1)(n + 1) control points P(i,j),
//
//   p(u, v) = Σi Σj B(m,i)(u)·B(n,j)(v)·P(i,j),   (u, v) in [0, 1]²,
//
// the bicubic case being the texts' uᵀ M_B P M_Bᵀ v. Points and derivatives by de Casteljau in
// each direction; the normal ∂p/∂u × ∂p/∂v, unit, with degenerate edges (a row of equal control
// points, as at the Utah teapot's lid and bottom poles, where one partial derivative vanishes)
// handled by taking the limit from inside the patch. Tessellation gives an indexed triangle mesh
// with normals and (u, v) texture coordinates, its triangles counter-clockwise about the normal.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "facet/geom/mesh.hpp"

namespace facet::geom {

struct BezierPatch {
  int degree_u = 3, degree_v = 3;
  std::vector<glm::dvec3> points;  // P(i,j) at i·(degree_v + 1) + j: i along u, j along v

  const glm::dvec3& at(int i, int j) const {
    return points[static_cast<std::size_t>(i * (degree_v + 1) + j)];
  }
  // Throws kInvalidArgument for degrees outside [1, 16] or the wrong number of points.
  void validate() const;
};

glm::dvec3 patch_point(const BezierPatch& patch, double u, double v);
glm::dvec3 patch_du(const BezierPatch& patch, double u, double v);     // ∂p/∂u
glm::dvec3 patch_dv(const BezierPatch& patch, double u, double v);     // ∂p/∂v
glm::dvec3 patch_twist(const BezierPatch& patch, double u, double v);  // ∂²p/∂u∂v
// The unit normal ∂p/∂u × ∂p/∂v; at a degenerate point, its limit from inside the patch; (0, 0,
// 0) only for a patch degenerate everywhere near (u, v).
glm::dvec3 patch_normal(const BezierPatch& patch, double u, double v);

// The patch split at u (or v) into two patches of the same degrees, each over [0, 1]².
std::pair<BezierPatch, BezierPatch> split_patch_u(const BezierPatch& patch, double u);
std::pair<BezierPatch, BezierPatch> split_patch_v(const BezierPatch& patch, double v);

// Each patch as a (divisions + 1)² grid of vertices (positions, normals, texture coordinates
// (u, v)) and 2·divisions² triangles. divisions in [1, 256].
Mesh tessellate(std::span<const BezierPatch> patches, int divisions);

}  // namespace facet::geom
