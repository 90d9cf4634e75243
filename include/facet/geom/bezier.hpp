// Bezier curves of any degree n over control points p0 … pn:
//
//   P(u) = Σ pk · B(n,k)(u),   B(n,k)(u) = C(n,k) u^k (1 − u)^(n−k),   u in [0, 1],
//
// with the binomial coefficients from C(n,k) = (n − k + 1)/k · C(n,k−1) (seed 002) and the
// Bernstein polynomials from B(n,k) = (1 − u)·B(n−1,k) + u·B(n−1,k−1). de Casteljau's algorithm
// evaluates the same curve by repeated linear interpolation; its triangle of points also splits
// the curve at u into two Bezier curves whose control points are the triangle's two sides.
// Functions taking control points throw kInvalidArgument when there are none.
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::geom {

// C(n, k) for 0 ≤ k ≤ n (0 outside), exact in doubles up to n = 1029 … well beyond any curve.
double binomial(int n, int k);

// B(n,k)(u), by the recursive relation.
double bernstein(int n, int k, double u);

// P(u) by the Bernstein sum.
glm::dvec3 bezier_point(std::span<const glm::dvec3> p, double u);

// de Casteljau's triangle at u: row 0 the control points, row r the n + 1 − r points
// (1 − u)·a + u·b of consecutive points of row r − 1; the last row is P(u).
std::vector<std::vector<glm::dvec3>> de_casteljau(std::span<const glm::dvec3> p, double u);
glm::dvec3 de_casteljau_point(std::span<const glm::dvec3> p, double u);

// The two halves of the curve at u: left has the triangle's first points, right its last (in
// order from P(u) to pn). Each is a Bezier curve of degree n over its own [0, 1].
struct BezierSplit {
  std::vector<glm::dvec3> left, right;
};
BezierSplit split_bezier(std::span<const glm::dvec3> p, double u);

// The control points of the derivative, a curve of degree n − 1: n·(p(k+1) − pk). (None for a
// single point.)
std::vector<glm::dvec3> derivative_points(std::span<const glm::dvec3> p);
// P′(u).
glm::dvec3 bezier_tangent(std::span<const glm::dvec3> p, double u);

// The same curve as degree n + 1: q0 = p0, q(n+1) = pn,
// qk = k/(n+1)·p(k−1) + (1 − k/(n+1))·pk.
std::vector<glm::dvec3> elevate_degree(std::span<const glm::dvec3> p);

// A polyline through the curve: recursive subdivision at ½ until the control polygon lies within
// `tolerance` of its chord (every control point's distance to the segment p0–pn), then its end
// points. `tolerance` > 0; at most 2^16 segments.
std::vector<glm::dvec3> flatten_bezier(std::span<const glm::dvec3> p, double tolerance);

// The same for a rational Bezier curve given by homogeneous control points (w·p, w), every w > 0:
// split in four dimensions, tested on the projected points (the curve lies in their convex hull).
std::vector<glm::dvec3> flatten_rational_bezier(std::span<const glm::dvec4> h, double tolerance);

}  // namespace facet::geom
