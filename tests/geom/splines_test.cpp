// Interpolating splines (Catmull–Rom, cardinal, Kochanek–Bartels), Lagrange interpolation,
// subdivision curves (Chaikin, four-point) and continuity at joins.
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/bspline.hpp"
#include "facet/geom/continuity.hpp"
#include "facet/geom/interpolating_splines.hpp"
#include "facet/geom/subdivision_curves.hpp"

namespace facet::geom {
namespace {

const std::vector<glm::dvec3> kPoints = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {5, 1, 0}, {6, 0, 2}};

TEST(Splines, CatmullRomInterpolatesWithNeighbourTangents) {
  const auto segments = catmull_rom(kPoints);
  ASSERT_EQ(segments.size(), 4u);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    EXPECT_EQ(segments[k][0], kPoints[k]);
    EXPECT_EQ(segments[k][3], kPoints[k + 1]);
  }
  // At an inner point the tangent is (p(k+1) − p(k−1)) / 2, the same on both sides: C¹ joins.
  for (std::size_t k = 1; k + 1 < kPoints.size(); ++k) {
    const glm::dvec3 want = (kPoints[k + 1] - kPoints[k - 1]) / 2.0;
    const std::array<glm::dvec3, 4>& before = segments[k - 1];
    const std::array<glm::dvec3, 4>& after = segments[k];
    EXPECT_LT(glm::distance(bezier_tangent(before, 1), want), 1e-12);
    EXPECT_LT(glm::distance(bezier_tangent(after, 0), want), 1e-12);
    EXPECT_TRUE(join_continuity(before, after).c1);
  }
}

TEST(Splines, TensionAndKochanekBartels) {
  // Tension 1: zero tangents, straight segments with the inner points at a third.
  const auto tight = cardinal_spline(kPoints, 1);
  for (const auto& s : tight) {
    EXPECT_LT(glm::distance(s[1], s[0]), 1e-12);
    EXPECT_LT(glm::distance(s[2], s[3]), 1e-12);
  }
  // Zero parameters are Catmull–Rom; continuity ≠ 0 breaks C¹ but keeps C⁰.
  const auto cr = catmull_rom(kPoints), kb = kochanek_bartels(kPoints, {});
  for (std::size_t k = 0; k < cr.size(); ++k) {
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(cr[k][i], kb[k][i]);
  }
  const auto corner = kochanek_bartels(kPoints, {0, -0.8, 0});
  const JoinContinuity j = join_continuity(corner[0], corner[1]);
  EXPECT_TRUE(j.c0);
  EXPECT_FALSE(j.c1);
  EXPECT_THROW(kochanek_bartels(kPoints, {2, 0, 0}), Error);
  EXPECT_THROW(catmull_rom(std::span(kPoints.data(), 1)), Error);
}

TEST(Splines, LagrangeInterpolation) {
  // Through the points at their parameters; the basis is 1 at its own knot and 0 at the others,
  // and sums to 1; a cubic through four of its own points is itself.
  const std::vector<double> u = {0, 0.2, 0.5, 0.9, 1};
  for (std::size_t k = 0; k < u.size(); ++k) {
    EXPECT_LT(glm::distance(lagrange_point(kPoints, u, u[k]), kPoints[k]), 1e-12);
    for (std::size_t j = 0; j < u.size(); ++j)
      EXPECT_NEAR(lagrange_basis(u, k, u[j]), k == j ? 1 : 0, 1e-12);
  }
  for (double t = 0; t <= 1; t += 0.1) {
    double sum = 0;
    for (std::size_t k = 0; k < u.size(); ++k) sum += lagrange_basis(u, k, t);
    EXPECT_NEAR(sum, 1, 1e-12);
    const auto f = [](double s) { return glm::dvec3(s, s * s * s - s, 2 * s * s); };
    const std::vector<glm::dvec3> cubic = {f(0), f(1.0 / 3), f(2.0 / 3), f(1)};
    EXPECT_LT(glm::distance(lagrange_point(cubic, {}, t), f(t)), 1e-12);
  }
  const std::vector<double> bad = {0, 0.5, 0.5, 0.7, 1};
  EXPECT_THROW(lagrange_point(kPoints, bad, 0.3), Error);
}

TEST(SubdivisionCurves, ChaikinConvergesToTheQuadraticBSpline) {
  const std::vector<glm::dvec3> c = chaikin(kPoints, 6);
  EXPECT_EQ(c.front(), kPoints.front());
  EXPECT_EQ(c.back(), kPoints.back());
  // The limit is the uniform quadratic B-spline of the polygon (from the first edge's midpoint to
  // the last's), joined to the kept end points by straight lines: every refined point lies near
  // that.
  BSpline s{2, uniform_knots(5, 2), kPoints, {}};
  std::vector<glm::dvec3> curve;
  for (int i = 0; i <= 3000; ++i) {
    const double t = i / 3000.0;
    curve.push_back(
        evaluate_bspline(s, s.domain_start() + t * (s.domain_end() - s.domain_start())));
    curve.push_back(kPoints[0] + t * 0.5 * (kPoints[1] - kPoints[0]));
    curve.push_back(kPoints[4] + t * 0.5 * (kPoints[3] - kPoints[4]));
  }
  for (std::size_t k = 1; k + 1 < c.size(); ++k) {
    double best = 1e9;
    for (const glm::dvec3& q : curve) best = std::min(best, glm::distance(c[k], q));
    EXPECT_LT(best, 0.01) << k;
  }
  // Closed: a square becomes a rounder polygon of 4·2^rounds points around the same centre.
  const std::vector<glm::dvec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<glm::dvec3> round = chaikin(square, 4, true);
  EXPECT_EQ(round.size(), 64u);
  glm::dvec3 centre(0);
  for (const glm::dvec3& q : round) centre += q / 64.0;
  EXPECT_LT(glm::distance(centre, {0.5, 0.5, 0}), 1e-12);
}

TEST(SubdivisionCurves, FourPointInterpolates) {
  const std::vector<glm::dvec3> f = four_point(kPoints, 3);
  EXPECT_EQ(f.size(), (kPoints.size() - 1) * 8 + 1);
  // The original points stay, every 2³ points.
  for (std::size_t k = 0; k < kPoints.size(); ++k) EXPECT_EQ(f[8 * k], kPoints[k]);
  // On a straight line the scheme keeps points on it, evenly spaced.
  const std::vector<glm::dvec3> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  const std::vector<glm::dvec3> l = four_point(line, 2);
  for (std::size_t k = 0; k < l.size(); ++k)
    EXPECT_LT(glm::distance(l[k], glm::dvec3(static_cast<double>(k) / 4)), 1e-12) << k;
  EXPECT_THROW(four_point(std::span(kPoints.data(), 1), 1), Error);
  EXPECT_THROW(chaikin(kPoints, 17), Error);
}

TEST(Continuity, JoinsOfBezierCurves) {
  const std::vector<glm::dvec3> a = {{0, 0, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0, 0}};
  // C²: b's first three points continue a's (b1 = 2a3 − a2, b2 = a1 + 4(a3 − a2)).
  const std::vector<glm::dvec3> b = {
      a[3], 2.0 * a[3] - a[2], a[1] + 4.0 * (a[3] - a[2]), {7, 2, 0}};
  JoinContinuity j = join_continuity(a, b);
  EXPECT_TRUE(j.c0 && j.c1 && j.c2 && j.g1);
  // G¹ only: the same direction, twice as long.
  const std::vector<glm::dvec3> g = {a[3], a[3] + 2.0 * (a[3] - a[2]), {6, -3, 0}, {8, 0, 0}};
  j = join_continuity(a, g);
  EXPECT_TRUE(j.c0 && j.g1);
  EXPECT_FALSE(j.c1);
  // A corner, and a gap.
  j = join_continuity(a, std::vector<glm::dvec3>{a[3], {3, 2, 0}});
  EXPECT_TRUE(j.c0);
  EXPECT_FALSE(j.g1);
  j = join_continuity(a, std::vector<glm::dvec3>{{3, 0.5, 0}, {4, 0, 0}});
  EXPECT_FALSE(j.c0);
  EXPECT_EQ(j.gap, glm::dvec3(0, 0.5, 0));
}

}  // namespace
}  // namespace facet::geom
