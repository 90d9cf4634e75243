// Bezier patches: corner interpolation and derivatives, the matrix form, the twist vector,
// subdivision, tessellation, and the Utah teapot's patches and mesh.
#include "facet/geom/bezier_patch.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/cubic_basis.hpp"
#include "facet/geom/teapot.hpp"

namespace facet::geom {
namespace {

BezierPatch random_patch(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> c(-1, 1);
  BezierPatch p;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) p.points.push_back({i + 0.3 * c(rng), j + 0.3 * c(rng), c(rng)});
  }
  return p;
}

TEST(BezierPatch, CornersAndCornerDerivatives) {
  const BezierPatch p = random_patch(1);
  EXPECT_LT(glm::distance(patch_point(p, 0, 0), p.at(0, 0)), 1e-14);
  EXPECT_LT(glm::distance(patch_point(p, 0, 1), p.at(0, 3)), 1e-14);
  EXPECT_LT(glm::distance(patch_point(p, 1, 0), p.at(3, 0)), 1e-14);
  EXPECT_LT(glm::distance(patch_point(p, 1, 1), p.at(3, 3)), 1e-14);
  EXPECT_LT(glm::distance(patch_du(p, 0, 0), 3.0 * (p.at(1, 0) - p.at(0, 0))), 1e-13);
  EXPECT_LT(glm::distance(patch_dv(p, 0, 0), 3.0 * (p.at(0, 1) - p.at(0, 0))), 1e-13);
  // The twist at a corner: 9(P11 − P10 − P01 + P00).
  EXPECT_LT(glm::distance(patch_twist(p, 0, 0),
                          9.0 * (p.at(1, 1) - p.at(1, 0) - p.at(0, 1) + p.at(0, 0))),
            1e-12);
}

TEST(BezierPatch, EqualsTheMatrixForm) {
  // p(u, v) = Σ b_i(u) b_j(v) P_ij with the Bezier blending functions (uᵀ M_B P M_Bᵀ v).
  const BezierPatch p = random_patch(2);
  for (double u = 0; u <= 1; u += 0.25) {
    for (double v = 0; v <= 1; v += 0.125) {
      const glm::dvec4 bu = blending(CubicBasis::kBezier, u), bv = blending(CubicBasis::kBezier, v);
      glm::dvec3 sum(0);
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) sum += bu[i] * bv[j] * p.at(i, j);
      }
      EXPECT_LT(glm::distance(patch_point(p, u, v), sum), 1e-13);
      // Derivatives against central differences; the normal is their cross product.
      const double h = 1e-6;
      const glm::dvec3 du = (patch_point(p, u + h, v) - patch_point(p, u - h, v)) / (2 * h);
      const glm::dvec3 dv = (patch_point(p, u, v + h) - patch_point(p, u, v - h)) / (2 * h);
      EXPECT_LT(glm::distance(patch_du(p, u, v), du), 1e-6);
      EXPECT_LT(glm::distance(patch_dv(p, u, v), dv), 1e-6);
      EXPECT_LT(glm::distance(patch_normal(p, u, v), glm::normalize(glm::cross(du, dv))), 1e-6);
    }
  }
}

TEST(BezierPatch, SubdivisionKeepsTheSurface) {
  const BezierPatch p = random_patch(3);
  const auto [left, right] = split_patch_u(p, 0.4);
  const auto [below, above] = split_patch_v(p, 0.7);
  for (double s = 0; s <= 1; s += 0.2) {
    for (double t = 0; t <= 1; t += 0.2) {
      EXPECT_LT(glm::distance(patch_point(left, s, t), patch_point(p, 0.4 * s, t)), 1e-13);
      EXPECT_LT(glm::distance(patch_point(right, s, t), patch_point(p, 0.4 + 0.6 * s, t)), 1e-13);
      EXPECT_LT(glm::distance(patch_point(below, s, t), patch_point(p, s, 0.7 * t)), 1e-13);
      EXPECT_LT(glm::distance(patch_point(above, s, t), patch_point(p, s, 0.7 + 0.3 * t)), 1e-13);
    }
  }
}

TEST(BezierPatch, DegenerateEdgesGetTheLimitNormal) {
  // A patch whose v = 0 edge is one point (a pole, like the teapot's lid): a dome over the
  // origin. The normal at the pole is the dome's axis.
  BezierPatch p;
  for (int i = 0; i < 4; ++i) {
    const double a = 1.5707963267948966 * i / 3;
    for (int j = 0; j < 4; ++j) {
      const double r = j / 3.0, z[4] = {1, 1, 0.6, 0};  // flat at the pole
      p.points.push_back({r * std::cos(a), r * std::sin(a), z[j]});
    }
  }
  EXPECT_EQ(glm::length(glm::cross(patch_du(p, 0.5, 0), patch_dv(p, 0.5, 0))), 0);
  for (double u : {0.0, 0.3, 1.0}) {
    const glm::dvec3 n = patch_normal(p, u, 0);
    EXPECT_NEAR(glm::length(n), 1, 1e-12);
    EXPECT_GT(std::abs(n.z), 0.999) << u;
  }
}

TEST(BezierPatch, TessellationAndBadInput) {
  const BezierPatch p = random_patch(4);
  const Mesh m = tessellate(std::span(&p, 1), 5);
  EXPECT_EQ(m.positions.size(), 36u);
  EXPECT_EQ(m.triangle_count(), 50u);
  EXPECT_EQ(m.texcoords.size(), 36u);
  EXPECT_NO_THROW(m.validate());
  EXPECT_EQ(m.texcoords[7], glm::vec2(0.2f, 0.2f));  // i = 1, j = 1
  // Triangles wind counter-clockwise about the normal.
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), m.normals[m.indices[3 * t]]), 0) << t;
  }
  BezierPatch bad;
  bad.points.resize(15);
  EXPECT_THROW(patch_point(bad, 0, 0), Error);
  EXPECT_THROW(tessellate(std::span(&p, 1), 0), Error);
}

TEST(Teapot, PatchesAndMesh) {
  const std::vector<BezierPatch> patches = teapot_patches();
  ASSERT_EQ(patches.size(), 32u);
  const Mesh m = teapot_mesh(8);
  EXPECT_EQ(m.positions.size(), 32u * 81);
  EXPECT_EQ(m.triangle_count(), 32u * 128);
  EXPECT_NO_THROW(m.validate());
  // No NaN and no zero normals, the poles included; y up, resting on y = 0, 3.15 tall.
  for (const glm::vec3& n : m.normals) {
    ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    ASSERT_NEAR(glm::length(n), 1, 1e-5);
  }
  const Bounds3 b = m.bounds();
  EXPECT_NEAR(b.min.y, 0, 1e-6);
  EXPECT_NEAR(b.max.y, 3.15, 1e-6);
  // The normals point out of the pot: at the lid's knob top up, on the body (patches 4 to 11,
  // below the rim) away from the axis.
  int up = 0, outward = 0, body = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3 p = m.positions[i], n = m.normals[i];
    if (p.y > 3.14f) up += n.y > 0.99f;
    if (i >= 4 * 81 && i < 12 * 81) {
      ++body;
      outward += glm::dot(glm::vec2(n.x, n.z), glm::vec2(p.x, p.z)) > 0;
    }
  }
  EXPECT_GT(up, 0);
  EXPECT_EQ(outward, body);
}

TEST(Teapot, ReaderErrorsNameTheLine) {
  const auto error_of = [](const std::string& text) {
    try {
      read_bpt(text, "t.bpt");
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInput);
      return std::string(e.what());
    }
    return std::string();
  };
  std::string one = "1\n";
  for (int i = 1; i <= 16; ++i) one += std::to_string(i) + (i < 16 ? "," : "\n");
  std::string vertices = "16\n";
  for (int i = 0; i < 16; ++i) vertices += "0, 0, 0\n";
  EXPECT_EQ(read_bpt(one + vertices, "t.bpt").size(), 1u);
  EXPECT_EQ(error_of(one + "15\n"), "t.bpt:4: ends where x was expected");
  EXPECT_EQ(error_of("0\n"), "t.bpt:1: the patch count must be a whole number in [1, 100000]");
  EXPECT_EQ(error_of(one + "2\n0,0,0\n0,0,0\n"), "t.bpt:2: vertex index 3 is past the 2 vertices");
  EXPECT_EQ(error_of("1\n1,2,x"), "t.bpt:2: expected a vertex index");
}

}  // namespace
}  // namespace facet::geom
