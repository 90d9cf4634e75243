// Parametric cubics in matrix form, as the texts write them:
//
//   p(u) = uᵀ M q,   u = (1, u, u², u³)ᵀ,
//
// where q holds four geometry values (points, or for Hermite two points and two tangents) and M
// is the basis's matrix, so c = M q are the polynomial's coefficients c0 … c3:
//
//   interpolating (M_I): q = (p0, p1, p2, p3), passed at u = 0, ⅓, ⅔, 1;
//   Hermite (M_H):       q = (p(0), p(1), p′(0), p′(1));
//   Bezier (M_B):        q = the four control points, interpolated at the ends;
//   B-spline (M_S):      q = four consecutive control points of a uniform cubic B-spline, the
//                        segment between the middle two (C² where segments join).
//
// The blending functions are b(u) = Mᵀ u, so p(u) = b(u)ᵀ q. Converting a curve to Bezier control
// points: q_B = M_B⁻¹ M q. The matrices are exact rationals; `to_double` gives them for
// evaluation.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/core/rational.hpp"

namespace facet::geom {

enum class CubicBasis { kInterpolating, kHermite, kBezier, kBSpline };

// Row-major: m[i][j] multiplies q_j in coefficient c_i.
using RationalMatrix = std::array<std::array<Rational, 4>, 4>;

RationalMatrix basis_matrix(CubicBasis basis);

RationalMatrix operator*(const RationalMatrix& a, const RationalMatrix& b);
// Gauss–Jordan; throws kInvalidArgument for a singular matrix.
RationalMatrix inverse(const RationalMatrix& m);

// M_B⁻¹ M: the matrix that turns this basis's geometry into Bezier control points.
RationalMatrix to_bezier_matrix(CubicBasis basis);

// The blending functions at u: b(u) = Mᵀ (1, u, u², u³).
glm::dvec4 blending(CubicBasis basis, double u);

// p(u) = b(u)ᵀ q.
glm::dvec3 evaluate_cubic(CubicBasis basis, std::span<const glm::dvec3, 4> q, double u);

// The curve's Bezier control points.
std::array<glm::dvec3, 4> to_bezier(CubicBasis basis, std::span<const glm::dvec3, 4> q);

}  // namespace facet::geom
