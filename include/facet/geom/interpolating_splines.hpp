// Interpolating curves through a sequence of points:
//
//   - Hermite splines whose tangents come from the neighbours: cardinal splines
//     m_k = (1 − c)·(p(k+1) − p(k−1))/2 with tension c, Catmull–Rom the case c = 0, and
//     Kochanek–Bartels with tension t, continuity c and bias b, whose outgoing and incoming
//     tangents at p_k are
//       out_k = ((1−t)(1+b)(1+c)/2)(p_k − p(k−1)) + ((1−t)(1−b)(1−c)/2)(p(k+1) − p_k),
//       in_k  = ((1−t)(1+b)(1−c)/2)(p_k − p(k−1)) + ((1−t)(1−b)(1+c)/2)(p(k+1) − p_k);
//     each segment p_k → p(k+1) is a Hermite cubic, given here as its Bezier control points
//     (p_k, p_k + out_k/3, p(k+1) − in_(k+1)/3, p(k+1)). The end tangents use the end point
//     itself as its missing neighbour.
//   - Lagrange interpolation: the polynomial of degree n through n + 1 points at parameters
//     u_0 < … < u_n, p(u) = Σ p_k L_k(u), L_k(u) = Π_(j≠k) (u − u_j)/(u_k − u_j).
#pragma once

#include <array>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace facet::geom {

struct KochanekBartels {
  double tension = 0, continuity = 0, bias = 0;  // each in [−1, 1]; all 0: Catmull–Rom
};

// The Bezier control points of each segment, one array per pair of consecutive points. Throws
// kInvalidArgument for fewer than two points or parameters outside [−1, 1].
std::vector<std::array<glm::dvec3, 4>> kochanek_bartels(std::span<const glm::dvec3> p,
                                                        const KochanekBartels& k);
std::vector<std::array<glm::dvec3, 4>> cardinal_spline(std::span<const glm::dvec3> p,
                                                       double tension);
std::vector<std::array<glm::dvec3, 4>> catmull_rom(std::span<const glm::dvec3> p);

// L_k(u) over the parameters `u` (strictly increasing).
double lagrange_basis(std::span<const double> u, std::size_t k, double t);
// p(t) through p_k at u_k; empty `u` means u_k = k / n.
glm::dvec3 lagrange_point(std::span<const glm::dvec3> p, std::span<const double> u, double t);

}  // namespace facet::geom
