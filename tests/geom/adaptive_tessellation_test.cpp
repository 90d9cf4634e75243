// Adaptive tessellation: the flatness bound holds for curves; every patch's triangles stay within
// the tolerance of the surface; a closed surface of patches with different curvatures stays closed
// (every edge shared, no cracks where counts differ); and the teapot needs fewer triangles than
// the coarsest uniform tessellation that meets the same tolerance.
#include "facet/geom/adaptive_tessellation.hpp"

#include <array>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/teapot.hpp"

namespace facet::geom {
namespace {

double distance_to_segment(glm::dvec3 x, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec3 ab = b - a;
  const double t =
      glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(x - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0;
  return glm::length(x - (a + t * ab));
}

// The worst distance between each triangle and the patch, sampled at the triangle's centroid and
// edge midpoints: the flat point against the surface at the same (u, v).
double worst_error(const BezierPatch& p, const Mesh& m) {
  double worst = 0;
  static constexpr std::array<std::array<double, 3>, 4> kWeights = {
      {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}}};
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    for (const auto& w : kWeights) {
      glm::dvec3 flat(0);
      glm::dvec2 uv(0);
      for (int k = 0; k < 3; ++k) {
        flat += w[static_cast<std::size_t>(k)] *
                glm::dvec3(m.positions[m.indices[t + static_cast<std::size_t>(k)]]);
        uv += w[static_cast<std::size_t>(k)] *
              glm::dvec2(m.texcoords[m.indices[t + static_cast<std::size_t>(k)]]);
      }
      worst = std::max(worst, glm::length(flat - patch_point(p, uv.x, uv.y)));
    }
  }
  return worst;
}

TEST(AdaptiveTessellation, FlatnessStepsBoundTheChordError) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> c(-3, 3);
  for (int trial = 0; trial < 50; ++trial) {
    const int degree = 2 + trial % 4;
    std::vector<glm::dvec3> p;
    for (int k = 0; k <= degree; ++k) p.push_back({c(rng), c(rng), c(rng)});
    for (double tolerance : {0.1, 0.01}) {
      const int n = flatness_steps(p, tolerance);
      double worst = 0;
      for (int s = 0; s < n; ++s) {
        const glm::dvec3 a = de_casteljau_point(p, static_cast<double>(s) / n),
                         b = de_casteljau_point(p, static_cast<double>(s + 1) / n);
        for (int k = 1; k < 16; ++k)
          worst =
              std::max(worst, distance_to_segment(de_casteljau_point(p, (s + k / 16.0) / n), a, b));
      }
      EXPECT_LE(worst, tolerance) << trial;
    }
  }
  const std::vector<glm::dvec3> line = {{0, 0, 0}, {1, 1, 0}, {2, 2, 0}, {3, 3, 0}};
  EXPECT_EQ(flatness_steps(line, 1e-9), 1);
  EXPECT_THROW(flatness_steps(line, 0), Error);
}

TEST(AdaptiveTessellation, EveryTeapotPatchWithinTheTolerance) {
  for (double tolerance : {0.05, 0.005}) {
    for (const BezierPatch& p : teapot_patches()) {
      const Mesh m = tessellate_adaptive(std::span(&p, 1), tolerance);
      m.validate();
      EXPECT_LE(worst_error(p, m), tolerance);
    }
  }
  // A flat patch is two triangles.
  BezierPatch flat{3, 3, {}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) flat.points.push_back({i, j, 0});
  EXPECT_EQ(tessellate_adaptive(std::span(&flat, 1), 0.01).triangle_count(), 2u);
}

// Six bicubic patches over the faces of a cube, pushed out to a bumpy sphere by a function of
// position alone, so shared edges have identical control points while each face curves its own
// way.
std::vector<BezierPatch> bumpy_ball() {
  const glm::dvec3 axes[6][3] = {
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}};
  std::vector<BezierPatch> patches;
  for (const auto& f : axes) {
    BezierPatch p{3, 3, {}};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const glm::dvec3 q = f[2] + (2.0 * i / 3 - 1) * f[0] + (2.0 * j / 3 - 1) * f[1];
        const double bump = 1 + 0.6 * std::sin(3 * q.x) * std::cos(2 * q.y) + 0.3 * q.z * q.z;
        p.points.push_back(q / glm::length(q) * bump);
      }
    }
    patches.push_back(std::move(p));
  }
  return patches;
}

TEST(AdaptiveTessellation, AClosedSurfaceStaysClosed) {
  for (double tolerance : {0.05, 0.01, 0.002}) {
    const Mesh m = tessellate_adaptive(bumpy_ball(), tolerance);
    // Weld by exact position; then every edge must be used once in each direction.
    std::map<std::array<float, 3>, std::uint32_t> id;
    std::vector<std::uint32_t> welded;
    for (const glm::vec3& p : m.positions)
      welded.push_back(
          id.try_emplace({p.x, p.y, p.z}, static_cast<std::uint32_t>(id.size())).first->second);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    std::size_t collapsed = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const std::uint32_t a = welded[m.indices[t]], b = welded[m.indices[t + 1]],
                          c = welded[m.indices[t + 2]];
      if (a == b || b == c || c == a) {
        ++collapsed;
        continue;
      }
      ++directed[{a, b}];
      ++directed[{b, c}];
      ++directed[{c, a}];
    }
    EXPECT_EQ(collapsed, 0u);
    std::size_t open = 0;
    for (const auto& [edge, n] : directed) {
      EXPECT_EQ(n, 1);
      open += directed.count({edge.second, edge.first}) == 0;
    }
    EXPECT_EQ(open, 0u) << tolerance;
    // Euler: a sphere.
    EXPECT_EQ(static_cast<long>(id.size()) - static_cast<long>(directed.size() / 2) +
                  static_cast<long>(m.triangle_count() - collapsed),
              2);
    for (const BezierPatch& p : bumpy_ball())
      EXPECT_LE(worst_error(p, tessellate_adaptive(std::span(&p, 1), tolerance)), tolerance);
  }
}

TEST(AdaptiveTessellation, FewerTrianglesThanUniformForTheSameTolerance) {
  const std::vector<BezierPatch> patches = teapot_patches();
  const double tolerance = 0.02;
  const std::size_t adaptive = tessellate_adaptive(patches, tolerance).triangle_count();
  int divisions = 1;
  for (;; ++divisions) {
    double worst = 0;
    for (const BezierPatch& p : patches)
      worst = std::max(worst, worst_error(p, tessellate(std::span(&p, 1), divisions)));
    if (worst <= tolerance) break;
  }
  const std::size_t uniform = patches.size() * 2 * static_cast<std::size_t>(divisions * divisions);
  EXPECT_LT(adaptive, uniform) << "uniform needs " << divisions << " divisions";
  std::printf("teapot within %.3g: adaptive %zu triangles, uniform %zu (%d divisions)\n", tolerance,
              adaptive, uniform, divisions);
}

}  // namespace
}  // namespace facet::geom
