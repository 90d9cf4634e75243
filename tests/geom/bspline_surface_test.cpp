// B-spline and NURBS surfaces: the Bezier patch as the clamped case, the basis derivatives and
// the surface's partial derivatives against finite differences, and exact quadrics — a cylinder
// extruded from the NURBS circle, a sphere revolved from a NURBS semicircle — with their normals,
// poles included.
#include "facet/geom/bspline_surface.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier_patch.hpp"
#include "support/random_points.hpp"

namespace facet::geom {
namespace {

TEST(BSplineSurface, ClampedBicubicIsTheBezierPatch) {
  const std::vector<glm::dvec3> p = testing::random_points(16, 1, 2);
  BezierPatch patch{3, 3, p};
  BSplineSurface s{3, 3, clamped_knots(4, 3), clamped_knots(4, 3), 4, 4, p, {}};
  for (double u = 0; u <= 1; u += 0.125) {
    for (double v = 0; v <= 1; v += 0.125) {
      const SurfacePoint q = evaluate_surface(s, u, v);
      EXPECT_LT(glm::length(q.point - patch_point(patch, u, v)), 1e-12);
      EXPECT_LT(glm::length(q.du - patch_du(patch, u, v)), 1e-11);
      EXPECT_LT(glm::length(q.dv - patch_dv(patch, u, v)), 1e-11);
    }
  }
}

TEST(BSplineSurface, DerivativesMatchFiniteDifferences) {
  const std::vector<double> knots = {0, 0, 0, 0.3, 0.5, 0.5, 0.8, 1, 1, 1};  // 7 points, degree 2
  for (double u : {0.1, 0.31, 0.5, 0.77, 0.95}) {
    const int span = find_span(knots, 2, 7, u);
    const std::vector<double> d = basis_derivatives(knots, 2, span, u);
    const double h = 1e-7;
    const std::vector<double> a = basis_functions(knots, 2, span, u - h),
                              b = basis_functions(knots, 2, span, u + h);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(d[k], (b[k] - a[k]) / (2 * h), 1e-6) << u;
  }
  // A rational surface with random weights, both partials.
  BSplineSurface s{2, 3, knots, clamped_knots(5, 3), 7, 5, testing::random_points(35, 2, 2), {}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> w(0.3, 3);
  for (int i = 0; i < 35; ++i) s.weights.push_back(w(rng));
  const double h = 1e-6;
  for (double u : {0.2, 0.45, 0.6}) {
    for (double v : {0.15, 0.5, 0.9}) {
      const SurfacePoint q = evaluate_surface(s, u, v);
      const glm::dvec3 du =
          (evaluate_surface(s, u + h, v).point - evaluate_surface(s, u - h, v).point) / (2 * h);
      const glm::dvec3 dv =
          (evaluate_surface(s, u, v + h).point - evaluate_surface(s, u, v - h).point) / (2 * h);
      EXPECT_LT(glm::length(q.du - du), 1e-5 * (1 + glm::length(du)));
      EXPECT_LT(glm::length(q.dv - dv), 1e-5 * (1 + glm::length(dv)));
    }
  }
}

TEST(BSplineSurface, ExactCylinderAndSphere) {
  // The NURBS circle swept 2 along z: radius 1 everywhere, the normal radial.
  const BSplineSurface cylinder = extrusion(nurbs_circle(1), {0, 0, 2});
  for (double u = 0; u <= 1; u += 1.0 / 64) {
    for (double v = 0; v <= 1; v += 0.25) {
      const glm::dvec3 p = evaluate_surface(cylinder, u, v).point;
      EXPECT_NEAR(std::hypot(p.x, p.y), 1, 1e-12);
      EXPECT_NEAR(p.z, 2 * v, 1e-12);
      const glm::dvec3 n = surface_normal(cylinder, u, v);
      EXPECT_NEAR(std::abs(glm::dot(n, glm::normalize(glm::dvec3(p.x, p.y, 0)))), 1, 1e-9);
    }
  }
  // A semicircle from the south pole to the north in the plane y = 0, revolved about z.
  const double r = std::sqrt(0.5);
  const BSpline semicircle{2,
                           {0, 0, 0, 0.5, 0.5, 1, 1, 1},
                           {{0, 0, -1}, {1, 0, -1}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},
                           {1, r, 1, r, 1}};
  const BSplineSurface sphere = revolution(semicircle);
  EXPECT_EQ(sphere.count_u, 9);
  EXPECT_EQ(sphere.count_v, 5);
  for (double u = 0; u <= 1; u += 1.0 / 32) {
    for (double v = 0; v <= 1; v += 1.0 / 32) {
      const glm::dvec3 p = evaluate_surface(sphere, u, v).point;
      EXPECT_NEAR(glm::length(p), 1, 1e-12);
      // The normal is ±p, also at the poles (v = 0 and 1), where ∂S/∂u vanishes.
      const glm::dvec3 n = surface_normal(sphere, u, v);
      EXPECT_NEAR(std::abs(glm::dot(n, p)), 1, 1e-6) << u << " " << v;
    }
  }
  const Mesh m = tessellate(sphere, 32, 16);
  EXPECT_EQ(m.positions.size(), 33u * 17);
  EXPECT_EQ(m.triangle_count(), 2u * 32 * 16);
  int outward = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.normals[i]), 1, 1e-6);
    outward += glm::dot(m.normals[i], m.positions[i]) > 0 ? 1 : -1;
  }
  EXPECT_EQ(std::abs(outward), static_cast<int>(m.positions.size()));  // all one way
  EXPECT_EQ(m.texcoords.back(), glm::vec2(1, 1));
}

TEST(BSplineSurface, BadSurfacesAreRejected) {
  BSplineSurface s{
      3, 3, clamped_knots(4, 3), clamped_knots(4, 3), 4, 4, testing::random_points(15, 4, 2), {}};
  EXPECT_THROW(s.validate(), Error);
  s.points.push_back({0, 0, 0});
  s.validate();
  s.weights.assign(16, 1);
  s.weights[3] = 0;
  EXPECT_THROW(s.validate(), Error);
  s.weights.clear();
  s.knots_v.pop_back();
  EXPECT_THROW(s.validate(), Error);
  EXPECT_THROW(revolution(BSpline{1, {0, 0, 1, 1}, {{1, 1, 0}, {1, 0, 1}}, {}}), Error);
  EXPECT_THROW(tessellate(extrusion(nurbs_circle(1), {0, 0, 1}), 0, 4), Error);
}

}  // namespace
}  // namespace facet::geom
