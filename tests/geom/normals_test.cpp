// Face normals, averaged vertex normals (angle- and area-weighted, with a crease angle) and the
// normal matrix.
#include "facet/geom/normals.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/builtin_meshes.hpp"
#include "facet/xform/normal_matrix.hpp"

namespace facet::geom {
namespace {

TEST(Normals, FaceNormalsFaceOutOfCounterClockwiseTriangles) {
  EXPECT_EQ(face_normal({0, 0, 0}, {2, 0, 0}, {0, 3, 0}), glm::vec3(0, 0, 1));
  EXPECT_EQ(face_normal({0, 0, 0}, {0, 3, 0}, {2, 0, 0}), glm::vec3(0, 0, -1));
  EXPECT_EQ(face_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), glm::vec3(0));
}

TEST(Normals, AngleWeightedCubeCornersPointAlongTheDiagonals) {
  // Each cube face is two triangles, so a corner lies in one or two of a face's triangles; angle
  // weighting gives every face 90° at every corner regardless, area weighting does not.
  const Mesh cube = color_cube();
  const Mesh smooth = with_vertex_normals(cube, NormalWeighting::kAngle);
  ASSERT_EQ(smooth.positions.size(), 8u);
  ASSERT_EQ(smooth.colors.size(), 8u);
  const glm::vec3 centre = 0.5f * (cube.bounds().min + cube.bounds().max);
  for (std::size_t i = 0; i < smooth.positions.size(); ++i) {
    const glm::vec3 diagonal = glm::normalize(smooth.positions[i] - centre);
    EXPECT_NEAR(glm::dot(smooth.normals[i], diagonal), 1, 1e-6f) << i;
  }
  const Mesh by_area = with_vertex_normals(cube, NormalWeighting::kArea);
  float worst = 1;
  for (std::size_t i = 0; i < by_area.positions.size(); ++i) {
    worst = std::min(worst,
                     glm::dot(by_area.normals[i], glm::normalize(by_area.positions[i] - centre)));
  }
  EXPECT_LT(worst, 0.99f);
}

TEST(Normals, CreaseAngleSplitsSharpCorners) {
  const Mesh cube = color_cube();
  // 90° between faces: a 60° crease splits each corner into three, one per face.
  const Mesh faceted = with_vertex_normals(cube, NormalWeighting::kAngle, 60);
  EXPECT_EQ(faceted.positions.size(), 24u);
  for (std::size_t f = 0; f < faceted.triangle_count(); ++f) {
    const std::uint32_t* i = &faceted.indices[3 * f];
    const glm::vec3 n =
        face_normal(faceted.positions[i[0]], faceted.positions[i[1]], faceted.positions[i[2]]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::dot(faceted.normals[i[k]], n), 1, 1e-6f);
  }
  // Just above 90°, the corners stay smooth.
  EXPECT_EQ(with_vertex_normals(cube, NormalWeighting::kAngle, 91).positions.size(), 8u);
}

TEST(Normals, TessellatedSphereNormalsApproachTheRadius) {
  // The sphere's faces face outwards, and normals averaged from them lie within 1° of p / |p|
  // (at the poles exactly, by symmetry).
  Mesh sphere = uv_sphere(24, 12);
  for (std::size_t f = 0; f < sphere.triangle_count(); ++f) {
    const std::uint32_t* i = &sphere.indices[3 * f];
    const glm::vec3 a = sphere.positions[i[0]], b = sphere.positions[i[1]],
                    c = sphere.positions[i[2]];
    EXPECT_GT(glm::dot(face_normal(a, b, c), a + b + c), 0) << f;
  }
  sphere.normals.clear();
  const Mesh smooth = with_vertex_normals(sphere);
  ASSERT_EQ(smooth.positions.size(), sphere.positions.size());
  for (std::size_t i = 0; i < smooth.positions.size(); ++i) {
    EXPECT_GT(glm::dot(smooth.normals[i], glm::normalize(smooth.positions[i])),
              std::cos(glm::radians(1.0f)))
        << i;
  }
  EXPECT_THROW(uv_sphere(2, 5), Error);
  EXPECT_THROW(uv_sphere(5, 1), Error);
}

TEST(Normals, NormalMatrixKeepsNormalsPerpendicular) {
  // The plane x = y has normal (1, −1, 0); scaling x by 2 turns its tangent (1, 1, 0) into
  // (2, 1, 0). The model-view itself would tilt the normal; the normal matrix does not.
  const glm::mat4 m = glm::scale(glm::mat4(1), {2, 1, 1});
  const glm::vec3 n{1, -1, 0}, tangent{2, 1, 0};
  EXPECT_NE(glm::dot(glm::vec3(m * glm::vec4(n, 0)), tangent), 0);
  EXPECT_NEAR(glm::dot(xform::normal_matrix(m) * n, tangent), 0, 1e-6f);
  // For a rotation it is the rotation.
  const glm::mat4 r = glm::rotate(glm::mat4(1), 0.7f, glm::normalize(glm::vec3(1, 2, 3)));
  const glm::mat3 nm = xform::normal_matrix(r);
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(nm[c][k], r[c][k], 1e-6f);
  }
}

}  // namespace
}  // namespace facet::geom
