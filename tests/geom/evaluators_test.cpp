// OpenGL evaluators: maps as Bezier curves and patches over their domains with GL's strides, the
// grid's exact end, EvalMesh's issue order for points, lines and fills, auto-normals (also of
// rational maps), the highest-dimension map winning, and GL's invalid values.
#include "facet/geom/evaluators.hpp"

#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/bezier_patch.hpp"
#include "support/random_points.hpp"

namespace facet::geom {
namespace {

TEST(Evaluators, Map1IsABezierCurveOverItsDomain) {
  const std::vector<glm::dvec3> p = testing::random_points(4, 1, 2);
  // Stride 5: two padding values after each point.
  std::vector<double> data;
  for (const glm::dvec3& q : p) data.insert(data.end(), {q.x, q.y, q.z, 99, 99});
  Evaluators e;
  e.map1(MapTarget::kVertex3, Map1::make(MapTarget::kVertex3, 2, 6, 5, 4, data));
  EXPECT_FALSE(e.eval_coord1(3).position);  // not enabled: no vertex
  e.enable1(MapTarget::kVertex3, true);
  for (double u = 2; u <= 6; u += 0.25) {
    const glm::dvec4 v = *e.eval_coord1(u).position;
    EXPECT_LT(glm::length(glm::dvec3(v) - bezier_point(p, (u - 2) / 4)), 1e-12);
    EXPECT_EQ(v.w, 1);
  }
  // MapGrid1 and EvalMesh1: i = n lands on u2 exactly, so the last vertex is the last point.
  e.map_grid1(7, 2, 6);
  const std::vector<EvalBatch> line = e.eval_mesh1(EvalMeshMode::kLine, 0, 7);
  ASSERT_EQ(line.size(), 1u);
  EXPECT_EQ(line[0].primitive, EvalPrimitive::kLineStrip);
  ASSERT_EQ(line[0].vertices.size(), 8u);
  EXPECT_EQ(glm::dvec3(*line[0].vertices.back().position), p.back());
  EXPECT_EQ(glm::dvec3(*line[0].vertices.front().position), p.front());
  EXPECT_EQ(e.eval_mesh1(EvalMeshMode::kPoint, 2, 4)[0].vertices.size(), 3u);
  EXPECT_THROW(e.eval_mesh1(EvalMeshMode::kFill, 0, 7), Error);
  // Colour and texture coordinates alongside: a linear colour ramp, a 2-component texture map.
  const double colors[] = {1, 0, 0, 1, 0, 0, 1, 1};
  const double tex[] = {0, 0, 1, 2};
  e.map1(MapTarget::kColor4, Map1::make(MapTarget::kColor4, 2, 6, 4, 2, colors));
  e.map1(MapTarget::kTexCoord2, Map1::make(MapTarget::kTexCoord2, 2, 6, 2, 2, tex));
  e.enable1(MapTarget::kColor4, true);
  e.enable1(MapTarget::kTexCoord2, true);
  const EvalVertex mid = e.eval_coord1(4);
  EXPECT_EQ(*mid.color, glm::dvec4(0.5, 0, 0.5, 1));
  EXPECT_EQ(*mid.texcoord, glm::dvec4(0.5, 1, 0, 1));  // missing components from (0, 0, 0, 1)
}

TEST(Evaluators, Map2IsTheBezierPatchWithGlStrides) {
  // The red book's layout: ctrlpoints[v][u][3] with ustride 3, vstride 12.
  const std::vector<glm::dvec3> p =
      testing::random_points(16, 2, 2);  // P(i,j) at i·4 + j, i along u
  std::vector<double> data(48);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 3; ++c)
        data[static_cast<std::size_t>(j * 12 + i * 3 + c)] =
            p[static_cast<std::size_t>(i * 4 + j)][c];
  const BezierPatch patch{3, 3, p};
  Evaluators e;
  e.map2(MapTarget::kVertex3, Map2::make(MapTarget::kVertex3, 0, 1, 3, 4, 0, 1, 12, 4, data));
  e.enable2(MapTarget::kVertex3, true);
  e.set_auto_normal(true);
  for (double u = 0; u <= 1; u += 0.25) {
    for (double v = 0; v <= 1; v += 0.25) {
      const EvalVertex x = e.eval_coord2(u, v);
      EXPECT_LT(glm::length(glm::dvec3(*x.position) - patch_point(patch, u, v)), 1e-12);
      const glm::dvec3 n = glm::normalize(glm::cross(patch_du(patch, u, v), patch_dv(patch, u, v)));
      EXPECT_LT(glm::length(*x.normal - n), 1e-9);
    }
  }
  // EvalMesh2 fill: quad strips of (i, j), (i, j + 1) for j from j1 to j2 − 1.
  e.map_grid2(8, 0, 1, 6, 0, 1);
  const std::vector<EvalBatch> fill = e.eval_mesh2(EvalMeshMode::kFill, 0, 8, 0, 6);
  ASSERT_EQ(fill.size(), 6u);
  for (const EvalBatch& b : fill) {
    EXPECT_EQ(b.primitive, EvalPrimitive::kQuadStrip);
    EXPECT_EQ(b.vertices.size(), 18u);
  }
  EXPECT_LT(glm::length(glm::dvec3(*fill[0].vertices[1].position) - patch_point(patch, 0, 1.0 / 6)),
            1e-12);
  EXPECT_LT(glm::length(glm::dvec3(*fill[0].vertices[2].position) - patch_point(patch, 1.0 / 8, 0)),
            1e-12);
  const Mesh m = eval_triangles(fill);
  EXPECT_EQ(m.triangle_count(), 2u * 8 * 6);
  EXPECT_EQ(m.normals.size(), m.positions.size());
  // Lines: the 7 rows (along u), then the 9 columns; points: the whole grid.
  const std::vector<EvalBatch> lines = e.eval_mesh2(EvalMeshMode::kLine, 0, 8, 0, 6);
  ASSERT_EQ(lines.size(), 7u + 9);
  EXPECT_EQ(lines[0].vertices.size(), 9u);
  EXPECT_EQ(lines[7].vertices.size(), 7u);
  EXPECT_EQ(e.eval_mesh2(EvalMeshMode::kPoint, 1, 3, 2, 5)[0].vertices.size(), 12u);
}

TEST(Evaluators, RationalMapsAndTheHigherDimensionWins) {
  // A quarter circle as a rational quadratic in MAP2_VERTEX_4 (extruded along v): the projected
  // points lie on the unit circle, the auto-normal is radial.
  const double r = std::sqrt(0.5);
  const double data[] = {1, 0, 0, 1, r, r, 0, r, 0, 1, 0, 1,   // v = 0 row, u along it
                         1, 0, 1, 1, r, r, r, r, 0, 1, 1, 1};  // v = 1
  Evaluators e;
  e.map2(MapTarget::kVertex4, Map2::make(MapTarget::kVertex4, 0, 1, 4, 3, 0, 1, 12, 2, data));
  e.map2(MapTarget::kVertex3,
         Map2::make(MapTarget::kVertex3, 0, 1, 3, 2, 0, 1, 6, 2, std::vector<double>(12, 0.0)));
  e.enable2(MapTarget::kVertex3, true);
  e.enable2(MapTarget::kVertex4, true);
  e.set_auto_normal(true);
  for (double u = 0; u <= 1; u += 0.125) {
    const EvalVertex x = e.eval_coord2(u, 0.5);
    const glm::dvec3 p = glm::dvec3(*x.position) / x.position->w;
    EXPECT_NEAR(std::hypot(p.x, p.y), 1, 1e-12);
    EXPECT_NEAR(p.z, 0.5, 1e-12);
    EXPECT_NEAR(std::abs(glm::dot(*x.normal, glm::dvec3(p.x, p.y, 0))), 1, 1e-9);
  }
}

TEST(Evaluators, InvalidValuesAreRejected) {
  const std::vector<double> data(64, 0.0);
  EXPECT_THROW(Map1::make(MapTarget::kVertex3, 1, 1, 3, 4, data), Error);
  EXPECT_THROW(Map1::make(MapTarget::kVertex3, 0, 1, 2, 4, data), Error);
  EXPECT_THROW(Map1::make(MapTarget::kVertex3, 0, 1, 3, 0, data), Error);
  EXPECT_THROW(Map1::make(MapTarget::kVertex3, 0, 1, 3, kMaxEvalOrder + 1, data), Error);
  EXPECT_THROW(Map1::make(MapTarget::kVertex4, 0, 1, 4, 20, data), Error);  // data too short
  EXPECT_THROW(Map2::make(MapTarget::kVertex3, 0, 1, 3, 4, 0, 0, 12, 4, data), Error);
  Evaluators e;
  EXPECT_THROW(e.map_grid1(0, 0, 1), Error);
  EXPECT_THROW(e.map_grid2(4, 0, 1, 0, 0, 1), Error);
}

}  // namespace
}  // namespace facet::geom
