// Tensor-product B-spline surfaces and their rational form (NURBS surfaces):
//
//   S(u, v) = Σi Σj N(i,p)(u)·N(j,q)(v)·w(i,j)·P(i,j) / Σi Σj N(i,p)(u)·N(j,q)(v)·w(i,j),
//
// degree p over the knots in u and q over the knots in v (each as for a curve, bspline.hpp), on
// [t_p, t_nu] × [s_q, s_nv]. The partial derivatives come from the basis functions' derivatives,
//
//   N′(i,p)(u) = p/(t_(i+p) − t_i)·N(i,p−1)(u) − p/(t_(i+p+1) − t_(i+1))·N(i+1,p−1)(u),
//
// and for the rational form by the quotient rule, S_u = (A_u − W_u·S)/W with A and W the sums
// above. Clamped knots on both sides with (p + 1) × (q + 1) points make the Bezier patch of those
// points; a NURBS circle swept along a line makes an exact cylinder, revolved a semicircle an
// exact sphere.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "facet/geom/bspline.hpp"
#include "facet/geom/mesh.hpp"

namespace facet::geom {

struct BSplineSurface {
  int degree_u = 3, degree_v = 3;
  std::vector<double> knots_u, knots_v;
  int count_u = 0, count_v = 0;    // control points in each direction
  std::vector<glm::dvec3> points;  // P(i,j) at i·count_v + j: i along u, j along v
  std::vector<double> weights;     // empty (all 1) or one positive weight per point

  const glm::dvec3& at(int i, int j) const {
    return points[static_cast<std::size_t>(i * count_v + j)];
  }
  // Throws kInvalidArgument as BSpline::validate does, for each direction, and for a point or
  // weight count other than count_u·count_v.
  void validate() const;
  double u_start() const { return knots_u[static_cast<std::size_t>(degree_u)]; }
  double u_end() const { return knots_u[static_cast<std::size_t>(count_u)]; }
  double v_start() const { return knots_v[static_cast<std::size_t>(degree_v)]; }
  double v_end() const { return knots_v[static_cast<std::size_t>(count_v)]; }
};

// The surface swept by moving `profile` along the straight line from its place to
// `profile + offset`: the profile's degree and knots in u, degree 1 on {0, 0, 1, 1} in v.
BSplineSurface extrusion(const BSpline& profile, glm::dvec3 offset);
// The surface of revolution of a profile curve in the plane y = 0 (x ≥ 0) about the z axis: the
// profile in v, the nine-point NURBS circle in u (weights multiplied).
BSplineSurface revolution(const BSpline& profile);

// The value N′(i,p)(u) for the p + 1 functions non-zero on `span` (with basis_functions' values).
std::vector<double> basis_derivatives(std::span<const double> knots, int degree, int span,
                                      double u);

struct SurfacePoint {
  glm::dvec3 point{0}, du{0}, dv{0};
};
// The point and both partial derivatives; (u, v) clamped to the domain.
SurfacePoint evaluate_surface(const BSplineSurface& s, double u, double v);
// The unit normal S_u × S_v, with the limit from inside at degenerate points.
glm::dvec3 surface_normal(const BSplineSurface& s, double u, double v);

// A (nu + 1) × (nv + 1) grid over the domain, with normals and texture coordinates mapped to
// [0, 1]²; nu, nv in [1, 1024].
Mesh tessellate(const BSplineSurface& s, int nu, int nv);

}  // namespace facet::geom
