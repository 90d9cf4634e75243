// Cube-map face selection: the texts' example, GL's orientation table and the seams.
#include "facet/pipeline/cube_map.hpp"

#include <random>

#include <cmath>

#include <gtest/gtest.h>

namespace facet::pipeline {
namespace {

TEST(CubeMap, TheTextsExampleSelectsTheNegativeXFace) {
  // R = (−4, 3, −1) is (−1, 0.75, −0.25) on the cube: the −X face. The texts remap the other two
  // components in order, s = (1 + y)/2 = 0.875 and t = (1 + z)/2 = 0.375; GL's table takes
  // sc = +rz and tc = −ry on −X, which puts the same direction at (0.375, 0.125).
  const CubeCoordinates c = cube_coordinates({-4, 3, -1});
  EXPECT_EQ(c.face, CubeFace::kNegativeX);
  EXPECT_FLOAT_EQ(c.ma, -4);
  const glm::vec3 on_cube = glm::vec3(-4, 3, -1) / std::abs(c.ma);
  EXPECT_FLOAT_EQ((1 + on_cube.y) / 2, 0.875f);
  EXPECT_FLOAT_EQ((1 + on_cube.z) / 2, 0.375f);
  EXPECT_FLOAT_EQ(c.st.x, 0.375f);
  EXPECT_FLOAT_EQ(c.st.y, 0.125f);
}

TEST(CubeMap, EachAxisHitsItsFaceAtTheCentre) {
  const glm::vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < kCubeFaces; ++f) {
    const CubeCoordinates c = cube_coordinates(3.0f * axes[f]);
    EXPECT_EQ(static_cast<int>(c.face), f);
    EXPECT_EQ(c.st, glm::vec2(0.5f, 0.5f));
  }
}

// The point on the cube for face coordinates, inverting GL's table.
glm::vec3 cube_point(CubeFace face, glm::vec2 st) {
  const float sc = 2 * st.x - 1, tc = 2 * st.y - 1;
  switch (face) {
    case CubeFace::kPositiveX:
      return {1, -tc, -sc};
    case CubeFace::kNegativeX:
      return {-1, -tc, sc};
    case CubeFace::kPositiveY:
      return {sc, 1, tc};
    case CubeFace::kNegativeY:
      return {sc, -1, -tc};
    case CubeFace::kPositiveZ:
      return {sc, -tc, 1};
    case CubeFace::kNegativeZ:
      return {-sc, -tc, -1};
  }
  return {};
}

TEST(CubeMap, FaceCoordinatesNameThePointTheDirectionMeets) {
  std::mt19937 rng(7);
  std::normal_distribution<float> n;
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 r{n(rng), n(rng), n(rng)};
    const CubeCoordinates c = cube_coordinates(r);
    const glm::vec3 expected = r / std::abs(c.ma);
    const glm::vec3 got = cube_point(c.face, c.st);
    EXPECT_NEAR(got.x, expected.x, 1e-5f);
    EXPECT_NEAR(got.y, expected.y, 1e-5f);
    EXPECT_NEAR(got.z, expected.z, 1e-5f);
  }
}

TEST(CubeMap, FaceDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 r{u(rng), u(rng), u(rng)};
    const glm::vec3 dr{u(rng), u(rng), u(rng)};
    const CubeCoordinates c = cube_coordinates(r);
    const float h = 1e-3f;
    const CubeCoordinates c2 = cube_coordinates(r + h * dr);
    if (c2.face != c.face) continue;
    const glm::vec2 fd = (c2.st - c.st) / h;
    const glm::vec2 d = cube_face_derivative(c, dr);
    EXPECT_NEAR(d.x, fd.x, 0.02f * (1 + std::abs(fd.x)));
    EXPECT_NEAR(d.y, fd.y, 0.02f * (1 + std::abs(fd.y)));
  }
}

TEST(CubeMap, SamplesTheFaceImageTheDirectionPoints) {
  Texture cube(TextureTarget::kCubeMap, TextureFormat::kL8);
  for (int f = 0; f < kCubeFaces; ++f) {
    const std::uint8_t value[] = {static_cast<std::uint8_t>(40 * f)};
    cube.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(value), static_cast<CubeFace>(f));
  }
  Sampler s;
  s.min_filter = TextureFilter::kNearest;
  s.wrap_s = s.wrap_t = TextureWrap::kClampToEdge;
  EXPECT_FLOAT_EQ(texture_cube(cube, s, {0.2f, -0.9f, 0.1f}, {}, {}).r, 120 / 255.0f);  // −Y
  EXPECT_FLOAT_EQ(texture_cube_lod(cube, s, {0.2f, 0.1f, -0.9f}, 0).r, 200 / 255.0f);   // −Z
}

}  // namespace
}  // namespace facet::pipeline
