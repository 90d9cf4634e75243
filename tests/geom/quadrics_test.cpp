// Quadrics: GLU's sphere, cylinder, cone and disks and GLUT's torus laid out as GLU lays them out
// (vertex for vertex against the formulas), closed and outward where they should be; the general
// ten-coefficient quadric's ray intersections and normals; spheres by subdivision of the
// tetrahedron and the octahedron.
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/quadric.hpp"
#include "facet/geom/quadric_meshes.hpp"
#include "facet/geom/sphere_subdivision.hpp"

namespace facet::geom {
namespace {

glm::dvec3 centroid(const Mesh& m, std::size_t t) {
  return (glm::dvec3(m.positions[m.indices[t]]) + glm::dvec3(m.positions[m.indices[t + 1]]) +
          glm::dvec3(m.positions[m.indices[t + 2]])) /
         3.0;
}

glm::dvec3 face_normal_of(const Mesh& m, std::size_t t) {
  const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
      c(m.positions[m.indices[t + 2]]);
  return glm::cross(b - a, c - a);
}

// Every triangle's winding agrees with the normals at its corners.
void expect_winding_matches_normals(const Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 n = face_normal_of(m, t);
    ASSERT_GT(glm::length(n), 0) << "collapsed triangle " << t / 3;
    for (int k = 0; k < 3; ++k)
      EXPECT_GT(glm::dot(n, glm::dvec3(m.normals[m.indices[t + k]])), 0) << "triangle " << t / 3;
  }
}

// Each undirected edge (by position) used by exactly two triangles, in opposite directions.
void expect_closed(const Mesh& m) {
  std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, int> directed;
  const auto key = [&](std::uint32_t i) {
    const glm::vec3 p = m.positions[i];
    return std::array<float, 3>{p.x, p.y, p.z};
  };
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k)
      ++directed[{key(m.indices[t + k]), key(m.indices[t + (k + 1) % 3])}];
  for (const auto& [edge, n] : directed) {
    EXPECT_EQ(n, 1);
    const auto back = directed.find({edge.second, edge.first});
    ASSERT_NE(back, directed.end());
    EXPECT_EQ(back->second, 1);
  }
}

TEST(QuadricMeshes, SphereIsGluSphere) {
  const int slices = 12, stacks = 7;
  const Mesh m = quadric_sphere(2, slices, stacks);
  ASSERT_EQ(m.positions.size(), static_cast<std::size_t>((slices + 1) * (stacks + 1)));
  // Two triangles per cell except one at each pole.
  EXPECT_EQ(m.triangle_count(), static_cast<std::size_t>(2 * slices * stacks - 2 * slices));
  for (int j = 0; j <= stacks; ++j) {
    for (int i = 0; i <= slices; ++i) {
      const std::size_t v = static_cast<std::size_t>(j * (slices + 1) + i);
      const double theta = 2 * std::numbers::pi * i / slices, phi = std::numbers::pi * j / stacks;
      const glm::dvec3 expected = 2.0 * glm::dvec3(std::sin(phi) * std::sin(theta),
                                                   std::sin(phi) * std::cos(theta), std::cos(phi));
      EXPECT_LT(glm::length(glm::dvec3(m.positions[v]) - expected), 1e-6);
      EXPECT_LT(glm::length(glm::dvec3(m.normals[v]) - expected / 2.0), 1e-6);
      EXPECT_FLOAT_EQ(m.texcoords[v].x, 1 - static_cast<float>(i) / slices);
      EXPECT_FLOAT_EQ(m.texcoords[v].y, 1 - static_cast<float>(j) / stacks);
    }
  }
  expect_winding_matches_normals(m);
  expect_closed(m);
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    EXPECT_GT(glm::dot(face_normal_of(m, t), centroid(m, t)), 0);
  // Inside: the same vertices, normals reversed, every triangle turned over.
  const Mesh in = quadric_sphere(2, slices, stacks, QuadricOrientation::kInside);
  EXPECT_EQ(in.positions, m.positions);
  EXPECT_EQ(in.normals[5], -m.normals[5]);
  expect_winding_matches_normals(in);
  for (std::size_t t = 0; t < in.indices.size(); t += 3)
    EXPECT_LT(glm::dot(face_normal_of(in, t), centroid(in, t)), 0);
}

TEST(QuadricMeshes, CylinderAndCone) {
  const Mesh m = quadric_cylinder(1, 0.5, 2, 16, 4);
  const double length = std::hypot(0.5, 2.0);
  for (int j = 0; j <= 4; ++j) {
    for (int i = 0; i <= 16; ++i) {
      const std::size_t v = static_cast<std::size_t>(j * 17 + i);
      const double theta = 2 * std::numbers::pi * i / 16, rho = 1 - 0.5 * j / 4;
      EXPECT_LT(glm::length(glm::dvec3(m.positions[v]) -
                            glm::dvec3(rho * std::sin(theta), rho * std::cos(theta), 2.0 * j / 4)),
                1e-6);
      EXPECT_LT(glm::length(glm::dvec3(m.normals[v]) - glm::dvec3(2 / length * std::sin(theta),
                                                                  2 / length * std::cos(theta),
                                                                  0.5 / length)),
                1e-6);
      EXPECT_FLOAT_EQ(m.texcoords[v].y, static_cast<float>(j) / 4);
    }
  }
  EXPECT_EQ(m.triangle_count(), 2u * 16 * 4);
  expect_winding_matches_normals(m);
  // A cone: the apex row collapses, one triangle per slice there.
  const Mesh cone = quadric_cylinder(1, 0, 1, 10, 3);
  EXPECT_EQ(cone.triangle_count(), 2u * 10 * 3 - 10);
  expect_winding_matches_normals(cone);
  EXPECT_THROW(quadric_cylinder(0, 0, 0, 8, 1), Error);
  EXPECT_THROW(quadric_cylinder(1, 1, -1, 8, 1), Error);
  EXPECT_THROW(quadric_cylinder(1, 1, 1, 1, 1), Error);
}

TEST(QuadricMeshes, DisksFaceUpAndCoverTheirArea) {
  const auto area = [](const Mesh& m) {
    double a = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) a += face_normal_of(m, t).z / 2;
    return a;
  };
  const Mesh disk = quadric_disk(0, 1, 64, 3);
  // A regular 64-gon's area, all triangles facing +z.
  EXPECT_NEAR(area(disk), 32 * std::sin(2 * std::numbers::pi / 64), 1e-6);
  expect_winding_matches_normals(disk);
  EXPECT_EQ(disk.triangle_count(), 2u * 64 * 3 - 64);
  const Mesh ring = quadric_disk(0.5, 1, 64, 2);
  EXPECT_NEAR(area(ring), (1 - 0.25) * 32 * std::sin(2 * std::numbers::pi / 64), 1e-6);
  // GLU's texture mapping: the outer rim on the circle of radius ½ about (½, ½).
  EXPECT_NEAR(glm::length(glm::dvec2(disk.texcoords[3]) - glm::dvec2(0.5)), 0.5, 1e-6);
  // A partial disk from 90° (+x) sweeping 90° (to −y): a quarter, in the fourth quadrant.
  const Mesh quarter = quadric_partial_disk(0, 1, 32, 1, 90, 90);
  EXPECT_NEAR(area(quarter), 16 * std::sin(std::numbers::pi / 64), 1e-6);
  for (const glm::vec3& p : quarter.positions) {
    EXPECT_GE(p.x, -1e-6);
    EXPECT_LE(p.y, 1e-6);
  }
  EXPECT_LT(glm::length(glm::dvec3(quarter.positions[0]) - glm::dvec3(1, 0, 0)), 1e-6);
  // A negative sweep runs the other way: the same quarter.
  const Mesh back = quadric_partial_disk(0, 1, 32, 1, 180, -90);
  EXPECT_NEAR(area(back), area(quarter), 1e-9);
  const Mesh inside = quadric_disk(0, 1, 8, 1, QuadricOrientation::kInside);
  EXPECT_LT(area(inside), 0);
  EXPECT_EQ(inside.normals[0], glm::vec3(0, 0, -1));
  EXPECT_THROW(quadric_disk(2, 1, 8, 1), Error);
  EXPECT_THROW(quadric_disk(0, 1, 8, 0), Error);
}

TEST(QuadricMeshes, TorusIsClosedAndOutward) {
  const Mesh m = torus(0.25, 1, 12, 24);
  EXPECT_EQ(m.triangle_count(), 2u * 12 * 24);
  expect_winding_matches_normals(m);
  expect_closed(m);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::dvec3 p(m.positions[v]);
    // Distance from the tube's centre circle.
    EXPECT_NEAR(std::hypot(std::hypot(p.x, p.y) - 1, p.z), 0.25, 1e-6);
  }
}

TEST(Quadric, RayIntersectionsAndNormals) {
  // The unit sphere from (0, 0, 5) looking down −z: t = 4 and 6, normal +z at the first.
  const Quadric sphere = ellipsoid({1, 1, 1});
  const std::vector<double> t = intersect_parameters(sphere, {0, 0, 5}, {0, 0, -1});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0], 4);
  EXPECT_DOUBLE_EQ(t[1], 6);
  const auto hit = intersect(sphere, {0, 0, 5}, {0, 0, -1});
  ASSERT_TRUE(hit);
  EXPECT_LT(glm::length(hit->normal - glm::dvec3(0, 0, 1)), 1e-15);
  // From inside, the first hit is the far side; a miss gives nothing; a tangent ray one root.
  EXPECT_DOUBLE_EQ(intersect(sphere, {0, 0, 0}, {1, 0, 0})->t, 1);
  EXPECT_FALSE(intersect(sphere, {0, 2, 5}, {0, 0, -1}));
  EXPECT_EQ(intersect_parameters(sphere, {1, 0, 5}, {0, 0, -1}).size(), 1u);
  // Random rays against an ellipsoid: every reported point is on it, its normal the gradient's
  // direction.
  const Quadric e = ellipsoid({2, 1, 0.5});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3);
  int hits = 0;
  for (int k = 0; k < 1000; ++k) {
    const glm::dvec3 p0(u(rng), u(rng), u(rng) + 6),
        d = glm::normalize(glm::dvec3(u(rng), u(rng), -6));
    for (double s : intersect_parameters(e, p0, d)) {
      EXPECT_NEAR(e.value(p0 + s * d), 0, 1e-12);
      ++hits;
    }
  }
  EXPECT_GT(hits, 100);
  // The linear case: a ray along the paraboloid's axis meets it once, at the vertex.
  const std::vector<double> axis = intersect_parameters(paraboloid_z(), {0, 0, 3}, {0, 0, -1});
  ASSERT_EQ(axis.size(), 1u);
  EXPECT_DOUBLE_EQ(axis[0], 3);
  // A ray inside the cylinder's wall direction never meets it; across, it does twice.
  EXPECT_TRUE(intersect_parameters(cylinder_z(1), {0, 0, 0}, {0, 0, 1}).empty());
  EXPECT_EQ(intersect_parameters(cylinder_z(1), {-5, 0, 0}, {1, 0, 0}),
            (std::vector<double>{4, 6}));
  // The cone and the hyperboloid through their standard points.
  EXPECT_NEAR(cone_z(std::numbers::pi / 4).value({1, 0, 1}), 0, 1e-15);
  EXPECT_NEAR(hyperboloid_z().value({1, 0, 0}), 0, 1e-15);
  EXPECT_LT(glm::length(glm::normalize(cylinder_z(2).gradient({0, 2, 7})) - glm::dvec3(0, 1, 0)),
            1e-15);
}

TEST(Quadric, TenCoefficientsAndAffineMaps) {
  // x² + 2y² + 3z² + 4xy + 5yz + 6xz + 7x + 8y + 9z + 10 at a point, by hand.
  const Quadric q = Quadric::from_coefficients(1, 2, 3, 4, 5, 6, 7, 8, 9, 10);
  const glm::dvec3 p(0.5, -1, 2);
  EXPECT_DOUBLE_EQ(q.value(p), 0.25 + 2 + 12 + 4 * -0.5 + 5 * -2 + 6 * 1 + 3.5 - 8 + 18 + 10);
  const glm::dvec4 h(p, 1);
  EXPECT_NEAR(glm::dot(h, q.homogeneous() * h), q.value(p), 1e-12);
  // The unit sphere scaled by (2, 1, 0.5) and moved is that ellipsoid, moved.
  const glm::dmat4 m = glm::translate(glm::dmat4(1), glm::dvec3(1, 2, 3)) *
                       glm::scale(glm::dmat4(1), glm::dvec3(2, 1, 0.5));
  const Quadric moved = transformed(ellipsoid({1, 1, 1}), m);
  for (const glm::dvec3& s : {glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0.6, 0, 0.8)}) {
    const glm::dvec3 image = glm::dvec3(m * glm::dvec4(s, 1));
    EXPECT_NEAR(moved.value(image), 0, 1e-12);
  }
  EXPECT_LT(moved.value({1, 2, 3}), 0);  // the centre is inside
  EXPECT_THROW(transformed(q, glm::dmat4(0)), Error);
}

TEST(SphereSubdivision, ConvergesToTheSphere) {
  for (BasePolyhedron base : {BasePolyhedron::kTetrahedron, BasePolyhedron::kOctahedron}) {
    const std::size_t f0 = base == BasePolyhedron::kTetrahedron ? 4 : 8;
    double previous = 1;
    for (int depth = 0; depth <= 5; ++depth) {
      const Mesh m = subdivided_sphere(base, depth);
      EXPECT_EQ(m.triangle_count(), f0 << (2 * depth));
      // Euler: V − E + F = 2 with E = 3F/2 (shared vertices).
      EXPECT_EQ(static_cast<long>(m.positions.size()) -
                    static_cast<long>(3 * m.triangle_count() / 2) +
                    static_cast<long>(m.triangle_count()),
                2);
      for (const glm::vec3& p : m.positions) EXPECT_NEAR(glm::length(p), 1, 1e-6);
      expect_winding_matches_normals(m);
      expect_closed(m);
      // How far the flat faces fall inside the sphere.
      double worst = 0;
      for (std::size_t t = 0; t < m.indices.size(); t += 3)
        worst = std::max(worst, 1 - glm::length(centroid(m, t)));
      EXPECT_LT(worst, previous);
      // The gap is quadratic in the edge length, which halves: the ratio tends to 4.
      if (depth >= 3) {
        EXPECT_GT(previous / worst, 3.2);
      }
      if (depth == 5) {
        EXPECT_GT(previous / worst, 3.9);
      }
      previous = worst;
    }
  }
  // The texts' tetrahedron: regular, its vertices at mutual distance √(8/3).
  const Mesh t = subdivided_sphere(BasePolyhedron::kTetrahedron, 0);
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      EXPECT_NEAR(glm::length(t.positions[a] - t.positions[b]), std::sqrt(8.0 / 3), 1e-6);
  EXPECT_THROW(subdivided_sphere(BasePolyhedron::kOctahedron, 11), Error);
}

}  // namespace
}  // namespace facet::geom
