// B-spline curves of any degree p over n control points and a knot vector of n + p + 1
// non-decreasing knots, and their rational form (NURBS):
//
//   C(u) = Σ N(i,p)(u)·wi·Pi / Σ N(i,p)(u)·wi,   u in [t_p, t_n],
//
// with the basis by the Cox–de Boor recursion
//
//   N(i,0)(u) = 1 if t_i ≤ u < t_(i+1), else 0 (the last non-empty span closed at t_n),
//   N(i,p)(u) = (u − t_i)/(t_(i+p) − t_i)·N(i,p−1)(u) + (t_(i+p+1) − u)/(t_(i+p+1) −
//   t_(i+1))·N(i+1,p−1)(u),
//
// 0/0 taken as 0. de Boor's algorithm evaluates the same curve by repeated interpolation of
// the p + 1 control points of u's knot span (in homogeneous coordinates when weighted, so a
// NURBS is a B-spline in 4D projected by w). Knot insertion (Boehm) adds a knot without changing
// the curve.
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::geom {

struct BSpline {
  int degree = 3;
  std::vector<double> knots;
  std::vector<glm::dvec3> points;
  std::vector<double> weights;  // empty: all 1 (non-rational); else one positive weight per point

  // Throws kInvalidArgument: degree < 1, fewer than degree + 1 points, a knot count other than
  // points + degree + 1, decreasing or non-finite knots, an empty domain, bad weights.
  void validate() const;
  double domain_start() const { return knots[static_cast<std::size_t>(degree)]; }
  double domain_end() const { return knots[points.size()]; }
};

// Knot vectors for n control points of degree p: uniform 0, 1, …, n + p (the curve on [p, n]);
// open (clamped) uniform on [0, 1], the end knots repeated p + 1 times so the curve interpolates
// its end points ({0,0,0,0,1,1,1,1} for four cubic points: the Bezier curve).
std::vector<double> uniform_knots(int n, int degree);
std::vector<double> clamped_knots(int n, int degree);

// The span i with t_i ≤ u < t_(i+1) in [degree, n − 1], u clamped to the domain (u at the end
// falls in the last non-empty span).
int find_span(std::span<const double> knots, int degree, int n, double u);

// N(i,p)(u) by the recursion itself (for tables and tests).
double cox_de_boor(std::span<const double> knots, int i, int degree, double u);

// The p + 1 basis values N(span−p,p)(u) … N(span,p)(u) that can be non-zero at u, and, when
// `table` is given, the whole triangle: row r the r + 1 values N(span−r,r)(u) … N(span,r)(u).
std::vector<double> basis_functions(std::span<const double> knots, int degree, int span, double u,
                                    std::vector<std::vector<double>>* table = nullptr);

// C(u) by de Boor's algorithm.
glm::dvec3 evaluate_bspline(const BSpline& curve, double u);

// The curve with knot u inserted once (u inside the domain); the same curve, one more point.
BSpline insert_knot(const BSpline& curve, double u);

// The curve as Bezier segments, one per non-empty knot span of the domain, in order: every
// distinct knot of [t_p, t_n] is inserted until it has multiplicity p, and the p + 1 control
// points of each span are then its Bezier points. Homogeneous (w·P, w), so a NURBS gives rational
// Bezier segments.
std::vector<std::vector<glm::dvec4>> bezier_segments(const BSpline& curve);

// A polyline through the curve, its Bezier segments flattened within `tolerance` (> 0).
std::vector<glm::dvec3> flatten_bspline(const BSpline& curve, double tolerance);

// The unit circle in the plane z = 0 as a NURBS: degree 2, nine control points on the square's
// corners and edge midpoints, weights 1 and √½, knots {0,0,0,¼,¼,½,½,¾,¾,1,1,1}.
BSpline nurbs_circle(double radius = 1);

}  // namespace facet::geom
