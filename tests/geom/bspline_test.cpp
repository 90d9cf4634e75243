// B-splines and NURBS: the Cox–de Boor basis (partition of unity, non-negativity, the Bezier case
// of {0,0,0,0,1,1,1,1}), de Boor's algorithm against the basis sum and the matrix form, knot
// insertion, and the exact NURBS circle.
#include "facet/geom/bspline.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/cubic_basis.hpp"
#include "support/random_points.hpp"

namespace facet::geom {
namespace {

TEST(BSpline, ClampedCubicBasisIsBernstein) {
  const std::vector<double> t = {0, 0, 0, 0, 1, 1, 1, 1};
  EXPECT_EQ(clamped_knots(4, 3), t);
  for (double u = 0; u <= 1; u += 1.0 / 32) {
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(cox_de_boor(t, i, 3, u), bernstein(3, i, u), 1e-14);
  }
  const std::vector<glm::dvec3> p = testing::random_points(4, 1, 4);
  BSpline c{3, t, p, {}};
  for (double u = 0; u <= 1; u += 0.1)
    EXPECT_LT(glm::length(evaluate_bspline(c, u) - de_casteljau_point(p, u)), 1e-12);
}

TEST(BSpline, BasisIsAPartitionOfUnity) {
  const std::vector<std::vector<double>> vectors = {uniform_knots(7, 3),
                                                    clamped_knots(7, 3),
                                                    {0, 0, 0, 1, 2, 2, 3.5, 4, 4, 4},
                                                    clamped_knots(9, 5),
                                                    {0, 0, 1, 1, 1, 2, 3, 3}};
  const int degrees[] = {3, 3, 2, 5, 1};
  for (std::size_t v = 0; v < vectors.size(); ++v) {
    const std::vector<double>& t = vectors[v];
    const int p = degrees[v];
    const int n = static_cast<int>(t.size()) - p - 1;
    const double a = t[static_cast<std::size_t>(p)], b = t[static_cast<std::size_t>(n)];
    for (int s = 0; s <= 64; ++s) {
      const double u = a + (b - a) * s / 64.0;
      double sum = 0;
      for (int i = 0; i < n; ++i) {
        const double value = cox_de_boor(t, i, p, u);
        EXPECT_GE(value, 0);
        sum += value;
      }
      EXPECT_NEAR(sum, 1, 1e-12) << "vector " << v << " u " << u;
      // The triangle's last row is the non-zero basis values.
      const int span = find_span(t, p, n, u);
      std::vector<std::vector<double>> table;
      const std::vector<double> row = basis_functions(t, p, span, u, &table);
      ASSERT_EQ(table.size(), static_cast<std::size_t>(p) + 1);
      for (int j = 0; j <= p; ++j)
        EXPECT_NEAR(row[static_cast<std::size_t>(j)], cox_de_boor(t, span - p + j, p, u), 1e-12);
    }
  }
}

TEST(BSpline, DeBoorEqualsTheBasisSumAndTheMatrixForm) {
  const std::vector<glm::dvec3> p = testing::random_points(8, 2, 4);
  BSpline c{3, {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.7, 1, 1, 1, 1}, p, {}};
  for (double u = 0; u <= 1; u += 1.0 / 50) {
    glm::dvec3 sum(0);
    for (int i = 0; i < 8; ++i)
      sum += cox_de_boor(c.knots, i, 3, u) * p[static_cast<std::size_t>(i)];
    EXPECT_LT(glm::length(evaluate_bspline(c, u) - sum), 1e-12) << u;
  }
  // Uniform knots: the segment over [3, 4] is the uniform cubic B-spline of the first four points
  // in the texts' matrix form (M_S).
  BSpline uniform{3, uniform_knots(4, 3), testing::random_points(4, 3, 4), {}};
  const std::array<glm::dvec3, 4> q = {uniform.points[0], uniform.points[1], uniform.points[2],
                                       uniform.points[3]};
  for (double u = 0; u <= 1; u += 0.125) {
    EXPECT_LT(
        glm::length(evaluate_bspline(uniform, 3 + u) - evaluate_cubic(CubicBasis::kBSpline, q, u)),
        1e-12);
  }
  // A clamped curve interpolates its end points.
  BSpline clamped{4, clamped_knots(8, 4), p, {}};
  EXPECT_LT(glm::length(evaluate_bspline(clamped, 0) - p.front()), 1e-12);
  EXPECT_LT(glm::length(evaluate_bspline(clamped, 1) - p.back()), 1e-12);
}

TEST(BSpline, KnotInsertionKeepsTheCurve) {
  BSpline c{3, clamped_knots(7, 3), testing::random_points(7, 4, 4), {1, 2, 0.5, 1, 3, 1, 1}};
  BSpline refined = c;
  for (double u : {0.1, 0.5, 0.5, 0.77, 0.9}) refined = insert_knot(refined, u);
  EXPECT_EQ(refined.points.size(), 12u);
  EXPECT_EQ(refined.knots.size(), 16u);
  EXPECT_TRUE(std::is_sorted(refined.knots.begin(), refined.knots.end()));
  for (double u = 0; u <= 1; u += 1.0 / 64)
    EXPECT_LT(glm::length(evaluate_bspline(refined, u) - evaluate_bspline(c, u)), 1e-12) << u;
  EXPECT_THROW(insert_knot(c, 1.5), Error);
}

TEST(BSpline, TheNurbsCircleIsExact) {
  for (double radius : {1.0, 2.5}) {
    const BSpline circle = nurbs_circle(radius);
    for (int s = 0; s <= 1000; ++s) {
      const glm::dvec3 p = evaluate_bspline(circle, s / 1000.0);
      EXPECT_NEAR(glm::length(p), radius, 1e-12 * radius);
      EXPECT_EQ(p.z, 0);
    }
    // A quarter per knot interval: u = ¼ is the top.
    EXPECT_LT(glm::length(evaluate_bspline(circle, 0.25) - glm::dvec3(0, radius, 0)), 1e-12);
  }
}

glm::dvec3 project(const glm::dvec4& h) {
  return glm::dvec3(h) / h.w;
}

// Decomposition into Bezier segments: the segments draw the same curve, span by span; a uniform
// cubic's one segment is M_B⁻¹ M_S times its points; the NURBS circle gives four rational
// quadratic quarter circles, middle weight √½.
TEST(BSpline, BezierSegmentsDrawTheSameCurve) {
  for (const BSpline& c :
       {BSpline{
            3, {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.7, 1, 1, 1, 1}, testing::random_points(8, 2, 4), {}},
        BSpline{2, uniform_knots(6, 2), testing::random_points(6, 7, 4), {}},
        BSpline{3, clamped_knots(7, 3), testing::random_points(7, 4, 4), {1, 2, 0.5, 1, 3, 1, 1}},
        nurbs_circle(2)}) {
    const std::vector<std::vector<glm::dvec4>> segments = bezier_segments(c);
    std::vector<double> spans;
    for (std::size_t i = static_cast<std::size_t>(c.degree); i < c.points.size(); ++i)
      if (c.knots[i] < c.knots[i + 1]) spans.push_back(c.knots[i]);
    spans.push_back(c.domain_end());
    ASSERT_EQ(segments.size() + 1, spans.size());
    for (std::size_t s = 0; s < segments.size(); ++s) {
      ASSERT_EQ(segments[s].size(), static_cast<std::size_t>(c.degree) + 1);
      for (double t = 0; t <= 1; t += 0.125) {
        // The rational Bezier point: de Casteljau in homogeneous coordinates.
        std::vector<glm::dvec4> row = segments[s];
        for (std::size_t r = 1; r < row.size(); ++r)
          for (std::size_t k = 0; k + r < row.size(); ++k)
            row[k] = (1 - t) * row[k] + t * row[k + 1];
        const double u = spans[s] + t * (spans[s + 1] - spans[s]);
        EXPECT_LT(glm::length(project(row[0]) - evaluate_bspline(c, u)), 1e-12) << s << " " << t;
      }
    }
  }
  const BSpline uniform{3, uniform_knots(4, 3), testing::random_points(4, 3, 4), {}};
  const std::array<glm::dvec3, 4> q = {uniform.points[0], uniform.points[1], uniform.points[2],
                                       uniform.points[3]};
  const std::array<glm::dvec3, 4> expected = to_bezier(CubicBasis::kBSpline, q);
  const std::vector<std::vector<glm::dvec4>> one = bezier_segments(uniform);
  ASSERT_EQ(one.size(), 1u);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_LT(glm::length(project(one[0][k]) - expected[k]), 1e-12);
  const std::vector<std::vector<glm::dvec4>> quarters = bezier_segments(nurbs_circle(1));
  ASSERT_EQ(quarters.size(), 4u);
  for (const std::vector<glm::dvec4>& quarter : quarters) {
    EXPECT_DOUBLE_EQ(quarter[0].w, 1);
    EXPECT_NEAR(quarter[1].w, std::sqrt(0.5), 1e-15);
    EXPECT_DOUBLE_EQ(quarter[2].w, 1);
  }
}

// Flattening: every vertex on the curve (on the circle, at its radius), every chord within the
// tolerance of it (a chord of a circle strays from it most at its middle).
TEST(BSpline, FlatteningStaysWithinTheTolerance) {
  for (double tolerance : {0.1, 0.01, 0.0001}) {
    const std::vector<glm::dvec3> line = flatten_bspline(nurbs_circle(1), tolerance);
    EXPECT_LT(glm::length(line.front() - line.back()), 1e-15);
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      EXPECT_NEAR(glm::length(line[i]), 1, 1e-12);
      EXPECT_GE(glm::length(0.5 * (line[i] + line[i + 1])), 1 - tolerance);
    }
    // Not needlessly fine: a circle within ε needs about π/√(2ε) chords.
    EXPECT_LT(static_cast<double>(line.size()), 3 * 3.1416 / std::sqrt(2 * tolerance)) << tolerance;
  }
  EXPECT_THROW(flatten_bspline(nurbs_circle(1), 0), Error);
}

TEST(BSpline, BadCurvesAreRejected) {
  const std::vector<glm::dvec3> p = testing::random_points(4, 5, 4);
  EXPECT_THROW((BSpline{0, {0, 1, 2, 3, 4}, p, {}}.validate()), Error);
  EXPECT_THROW((BSpline{3, {0, 0, 0, 0, 1, 1, 1}, p, {}}.validate()), Error);
  EXPECT_THROW((BSpline{3, {0, 0, 0, 1, 0, 1, 1, 1}, p, {}}.validate()), Error);
  EXPECT_THROW((BSpline{3, {0, 0, 0, 0, 0, 0, 0, 0}, p, {}}.validate()), Error);
  EXPECT_THROW((BSpline{3, clamped_knots(4, 3), p, {1, 1, -1, 1}}.validate()), Error);
  EXPECT_THROW((BSpline{3, clamped_knots(4, 3), p, {1, 1}}.validate()), Error);
  EXPECT_THROW((BSpline{4, clamped_knots(4, 3), p, {}}.validate()), Error);
  EXPECT_THROW(clamped_knots(2, 3), Error);
  try {
    BSpline{3, {0, 0, 0, 0, 1, 1, 1}, p, {}}.validate();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "b-spline: needs 8 knots (points + degree + 1), not 7");
  }
}

}  // namespace
}  // namespace facet::geom
