// Cubic bases in matrix form (exact rationals), Bezier curves of any degree, and the evaluation
// strategies, against the texts' known answers and exact properties.
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/cubic_basis.hpp"
#include "facet/geom/polynomial_eval.hpp"

namespace facet::geom {
namespace {

using R = Rational;

void expect_matrix(const RationalMatrix& m, const RationalMatrix& want) {
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(m[i][j], want[i][j]) << i << "," << j;
  }
}

TEST(CubicBasis, TheTextsMatricesExactly) {
  expect_matrix(basis_matrix(CubicBasis::kInterpolating),
                {{{1, 0, 0, 0},
                  {R(-11, 2), 9, R(-9, 2), 1},
                  {9, R(-45, 2), 18, R(-9, 2)},
                  {R(-9, 2), R(27, 2), R(-27, 2), R(9, 2)}}});
  expect_matrix(basis_matrix(CubicBasis::kHermite),
                {{{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}}});
  expect_matrix(basis_matrix(CubicBasis::kBezier),
                {{{1, 0, 0, 0}, {-3, 3, 0, 0}, {3, -6, 3, 0}, {-1, 3, -3, 1}}});
  expect_matrix(basis_matrix(CubicBasis::kBSpline), {{{R(1, 6), R(2, 3), R(1, 6), 0},
                                                      {R(-1, 2), 0, R(1, 2), 0},
                                                      {R(1, 2), -1, R(1, 2), 0},
                                                      {R(-1, 6), R(1, 2), R(-1, 2), R(1, 6)}}});
}

TEST(CubicBasis, ConversionsToBezier) {
  // M_B⁻¹ M_S = ⅙ [1 4 1 0; 0 4 2 0; 0 2 4 0; 0 1 4 1] and M_B⁻¹ M_I of the texts.
  expect_matrix(to_bezier_matrix(CubicBasis::kBSpline), {{{R(1, 6), R(2, 3), R(1, 6), 0},
                                                          {0, R(2, 3), R(1, 3), 0},
                                                          {0, R(1, 3), R(2, 3), 0},
                                                          {0, R(1, 6), R(2, 3), R(1, 6)}}});
  expect_matrix(to_bezier_matrix(CubicBasis::kInterpolating), {{{1, 0, 0, 0},
                                                                {R(-5, 6), 3, R(-3, 2), R(1, 3)},
                                                                {R(1, 3), R(-3, 2), 3, R(-5, 6)},
                                                                {0, 0, 0, 1}}});
  // Hermite: the inner control points are a third of the end tangents in.
  expect_matrix(to_bezier_matrix(CubicBasis::kHermite),
                {{{1, 0, 0, 0}, {1, 0, R(1, 3), 0}, {0, 1, 0, R(-1, 3)}, {0, 1, 0, 0}}});
  expect_matrix(to_bezier_matrix(CubicBasis::kBezier),
                {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
  const RationalMatrix singular{{{1, 2, 0, 0}, {2, 4, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  EXPECT_THROW(inverse(singular), Error);
}

TEST(CubicBasis, EveryBasisDrawsTheSameCurveAsItsBezierPoints) {
  const std::array<glm::dvec3, 4> q = {glm::dvec3(0, 0, 0), glm::dvec3(1, 2, 0),
                                       glm::dvec3(3, 3, 1), glm::dvec3(4, 0, 2)};
  for (CubicBasis b : {CubicBasis::kInterpolating, CubicBasis::kHermite, CubicBasis::kBezier,
                       CubicBasis::kBSpline}) {
    const std::array<glm::dvec3, 4> bezier = to_bezier(b, q);
    for (double u = 0; u <= 1; u += 0.125) {
      EXPECT_LT(glm::length(evaluate_cubic(b, q, u) - de_casteljau_point(bezier, u)), 1e-12);
    }
  }
  // The interpolating curve passes its points at 0, ⅓, ⅔, 1; Hermite has its end tangents.
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT(glm::length(evaluate_cubic(CubicBasis::kInterpolating, q, k / 3.0) -
                          q[static_cast<std::size_t>(k)]),
              1e-12);
  }
  const std::array<glm::dvec3, 4> h = to_bezier(CubicBasis::kHermite, q);
  EXPECT_LT(glm::length(bezier_tangent(h, 0) - q[2]), 1e-12);
  EXPECT_LT(glm::length(bezier_tangent(h, 1) - q[3]), 1e-12);
}

TEST(CubicBasis, BlendingFunctionsSumToOne) {
  for (double u = 0; u <= 1; u += 0.05) {
    for (CubicBasis b : {CubicBasis::kInterpolating, CubicBasis::kBezier, CubicBasis::kBSpline}) {
      const glm::dvec4 w = blending(b, u);
      EXPECT_NEAR(w.x + w.y + w.z + w.w, 1, 1e-12);
    }
    const glm::dvec4 bezier = blending(CubicBasis::kBezier, u),
                     spline = blending(CubicBasis::kBSpline, u);
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(bezier[k], -1e-15);
      EXPECT_GE(spline[k], -1e-15);
      EXPECT_NEAR(bezier[k], bernstein(3, k, u), 1e-12);
    }
  }
}

TEST(Bezier, BinomialsAndBernsteinPolynomials) {
  const double row10[11] = {1, 10, 45, 120, 210, 252, 210, 120, 45, 10, 1};
  for (int k = 0; k <= 10; ++k) EXPECT_EQ(binomial(10, k), row10[k]);
  for (int n = 1; n < 40; ++n) {
    for (int k = 1; k < n; ++k)
      EXPECT_EQ(binomial(n, k), binomial(n - 1, k - 1) + binomial(n - 1, k));
  }
  EXPECT_EQ(binomial(5, 7), 0);
  for (int n : {1, 2, 5, 12}) {
    for (double u = 0; u <= 1; u += 0.1) {
      double sum = 0;
      for (int k = 0; k <= n; ++k) {
        const double b = bernstein(n, k, u);
        EXPECT_GE(b, 0);
        EXPECT_NEAR(b, binomial(n, k) * std::pow(u, k) * std::pow(1 - u, n - k), 1e-13);
        sum += b;
      }
      EXPECT_NEAR(sum, 1, 1e-13);
    }
  }
}

TEST(Bezier, DeCasteljauEqualsTheBernsteinSum) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> c(-5, 5);
  for (int n = 0; n <= 9; ++n) {
    std::vector<glm::dvec3> p;
    for (int k = 0; k <= n; ++k) p.push_back({c(rng), c(rng), c(rng)});
    for (double u = 0; u <= 1; u += 1.0 / 16) {
      EXPECT_LT(glm::length(de_casteljau_point(p, u) - bezier_point(p, u)), 1e-11) << n;
    }
    // The curve interpolates its end points.
    EXPECT_EQ(de_casteljau_point(p, 0), p.front());
    EXPECT_EQ(de_casteljau_point(p, 1), p.back());
  }
  EXPECT_THROW(bezier_point({}, 0.5), Error);
  EXPECT_THROW(de_casteljau({}, 0.5), Error);
}

TEST(Bezier, SubdivisionTangentsAndDegreeElevation) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 3, 0}, {3, 4, 1}, {5, 1, 0}, {6, 0, 2}};
  const double u = 0.3;
  const BezierSplit s = split_bezier(p, u);
  ASSERT_EQ(s.left.size(), p.size());
  ASSERT_EQ(s.right.size(), p.size());
  EXPECT_EQ(s.left.back(), s.right.front());
  for (double t = 0; t <= 1; t += 0.125) {
    EXPECT_LT(glm::length(de_casteljau_point(s.left, t) - de_casteljau_point(p, t * u)), 1e-12);
    EXPECT_LT(glm::length(de_casteljau_point(s.right, t) - de_casteljau_point(p, u + t * (1 - u))),
              1e-12);
  }
  // End tangents n(p1 − p0) and n(pn − pn−1); the tangent against a central difference.
  EXPECT_LT(glm::length(bezier_tangent(p, 0) - 4.0 * (p[1] - p[0])), 1e-12);
  EXPECT_LT(glm::length(bezier_tangent(p, 1) - 4.0 * (p[4] - p[3])), 1e-12);
  const double h = 1e-6;
  const glm::dvec3 numeric = (bezier_point(p, 0.6 + h) - bezier_point(p, 0.6 - h)) / (2 * h);
  EXPECT_LT(glm::length(bezier_tangent(p, 0.6) - numeric), 1e-6);
  EXPECT_EQ(bezier_tangent(std::vector<glm::dvec3>{{1, 2, 3}}, 0.5), glm::dvec3(0));
  // Elevation keeps the curve and adds a point.
  std::vector<glm::dvec3> q = p;
  for (int i = 0; i < 3; ++i) q = elevate_degree(q);
  ASSERT_EQ(q.size(), p.size() + 3);
  for (double t = 0; t <= 1; t += 0.1)
    EXPECT_LT(glm::length(de_casteljau_point(q, t) - de_casteljau_point(p, t)), 1e-12);
}

TEST(Bezier, FlatteningMeetsItsTolerance) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {0, 10, 0}, {10, 10, 0}, {10, 0, 0}};
  for (double tolerance : {1.0, 0.1, 0.001}) {
    const std::vector<glm::dvec3> line = flatten_bezier(p, tolerance);
    EXPECT_EQ(line.front(), p.front());
    EXPECT_EQ(line.back(), p.back());
    // Every point of the curve lies within the tolerance of the polyline (the control polygon
    // of each piece bounds it, and lies within the tolerance of the piece's chord).
    for (double u = 0; u <= 1; u += 1.0 / 2048) {
      const glm::dvec3 c = de_casteljau_point(p, u);
      double best = 1e9;
      for (std::size_t k = 0; k + 1 < line.size(); ++k) {
        const glm::dvec3 a = line[k], ab = line[k + 1] - a;
        const double t = std::clamp(glm::dot(c - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
        best = std::min(best, glm::length(c - (a + t * ab)));
      }
      EXPECT_LE(best, tolerance) << tolerance << " at " << u;
    }
    if (tolerance < 0.01) {
      EXPECT_GT(line.size(), 20u);
    }
  }
  EXPECT_THROW(flatten_bezier(p, 0), Error);
}

TEST(PolynomialEval, ForwardDifferencesEqualHorner) {
  // The texts' p(u) = 1 + 3u + 2u² + u³.
  const double c[4] = {1, 3, 2, 1};
  const double h = 0.1;
  const ForwardDifferences f = forward_differences(c, 0, h, 20);
  ASSERT_EQ(f.values.size(), 21u);
  for (int k = 0; k <= 20; ++k) {
    const double u = k * h;
    EXPECT_NEAR(f.values[static_cast<std::size_t>(k)], polynomial_horner(c, u), 1e-12);
    EXPECT_NEAR(polynomial_direct(c, u), polynomial_horner(c, u), 1e-12);
  }
  // Δ³ of a cubic is constant: 3!·c3·h³.
  ASSERT_EQ(f.table.size(), 4u);
  for (double d : f.table[3]) EXPECT_NEAR(d, 6 * h * h * h, 1e-12);
  EXPECT_EQ(f.table[0].size(), 21u);
  EXPECT_EQ(f.table[3].size(), 18u);
  EXPECT_NEAR(f.table[1][0], polynomial_horner(c, h) - polynomial_horner(c, 0), 1e-12);
  EXPECT_EQ(polynomial_horner(c, 2), 1 + 6 + 8 + 8);
  EXPECT_THROW(forward_differences({}, 0, 1, 3), Error);
  EXPECT_THROW(forward_differences(c, 0, 1, -1), Error);
}

}  // namespace
}  // namespace facet::geom
