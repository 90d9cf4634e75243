// Face normals, averaged vertex normals (angle- and area-weighted, with a crease angle) and the
// normal matrix.
#include "facet/geom/normals.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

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
  // A UV sphere of 24 × 12: the averaged normal at each vertex is within 1° of p / |p|.
  Mesh sphere;
  const int slices = 24, stacks = 12;
  for (int j = 0; j <= stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const float theta = 3.14159265f * float(j) / float(stacks);
      const float phi = 6.2831853f * float(i) / float(slices);
      sphere.positions.push_back(
          {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * slices + i % slices); };
  for (int j = 1; j + 1 < stacks; ++j) {  // skip the pole rows, whose vertices repeat
    for (int i = 0; i < slices; ++i) {
      for (std::uint32_t v :
           {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i + 1, j)})
        sphere.indices.push_back(v);
    }
  }
  const Mesh smooth = with_vertex_normals(sphere);
  for (std::size_t i = 0; i < smooth.positions.size(); ++i) {
    const glm::vec3 p = glm::normalize(smooth.positions[i]);
    // Rows on the open edge of the band have faces on one side only.
    if (std::abs(p.z) > std::cos(3.14159265f / stacks) - 1e-4f) continue;
    if (std::abs(p.z) > std::cos(2 * 3.14159265f / stacks) - 1e-4f) continue;
    EXPECT_GT(glm::dot(smooth.normals[i], p), std::cos(glm::radians(1.0f))) << i;
  }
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
