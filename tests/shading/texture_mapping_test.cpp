// The checkerboard and two-part mapping: known points on each intermediate surface, each second
// mapping, and meshes mapped without a triangle interpolating across a seam.
#include "facet/shading/texture_mapping.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/geom/builtin_meshes.hpp"
#include "facet/geom/normals.hpp"
#include "facet/shading/procedural_textures.hpp"

namespace facet::shading {
namespace {

TEST(Checkerboard, TheTextsSixtyFourByEightImage) {
  const pipeline::Texture t = checkerboard_texture();
  ASSERT_EQ(t.width(), 64);
  ASSERT_EQ(t.height(), 64);
  EXPECT_EQ(t.format(), pipeline::TextureFormat::kRgb8);
  const pipeline::TextureLevel& l = t.level(0);
  int light = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      // c = ((i & 0x8) == 0) ^ ((j & 0x8) == 0), row i, column j.
      const bool expected = ((i & 0x8) == 0) != ((j & 0x8) == 0);
      EXPECT_EQ(l.at(j, i), expected ? glm::vec4(1) : glm::vec4(0, 0, 0, 1)) << i << "," << j;
      light += expected;
    }
  EXPECT_EQ(light, 64 * 32);
  EXPECT_EQ(t.level_count(), 7);        // mipmapped, down to grey
  EXPECT_EQ(t.level(3).at(0, 0).r, 0);  // level 3 is 8×8 squares of one texel each
  EXPECT_NEAR(t.level(6).at(0, 0).r, 128 / 255.0f, 0.5f / 255);
}

TEST(Checkerboard, OtherSizesColoursAndRefusals) {
  const pipeline::Texture t =
      checkerboard_texture({.size = 4, .square = 1, .dark = {1, 0, 0}, .light = {0, 0, 1}});
  EXPECT_EQ(t.level(0).at(0, 0), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(t.level(0).at(1, 0), glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(t.level(0).at(1, 1), glm::vec4(1, 0, 0, 1));
  EXPECT_THROW(checkerboard_texture({.size = 0}), Error);
  EXPECT_THROW(checkerboard_texture({.size = 8, .square = 0}), Error);
}

void expect_st(glm::vec2 got, glm::vec2 want) {
  EXPECT_NEAR(got.x, want.x, 1e-5f);
  EXPECT_NEAR(got.y, want.y, 1e-5f);
}

TextureMapping unit_mapping(IntermediateSurface surface, SecondMapping second) {
  TextureMapping m;
  m.surface = surface;
  m.second = second;
  m.radius = 1;
  m.height = 2;
  m.extent = glm::vec3(2);
  return m;
}

TEST(TextureMapping, CylinderAroundTheAxisAndAlongIt) {
  const auto m = unit_mapping(IntermediateSurface::kCylinder, SecondMapping::kIntermediateNormal);
  const glm::vec3 none{0};
  expect_st(map_point(m, {0, -1, 1}, none), {0.5f, 0});  // front, bottom
  expect_st(map_point(m, {1, 1, 0}, none), {0.75f, 1});  // right, top
  expect_st(map_point(m, {-1, 0, 0}, none), {0.25f, 0.5f});
  expect_st(map_point(m, {0, 0, -1e-3f}, none), {0, 0.5f});  // the seam, behind
  // Straight out from the axis: inner points keep their height.
  expect_st(map_point(m, {0.5f, 0.5f, 0}, none), {0.75f, 0.75f});
  // From the centre: the ray through (0.5, 0.5, 0) meets the side at height 1.
  const auto c = unit_mapping(IntermediateSurface::kCylinder, SecondMapping::kCentroid);
  expect_st(map_point(c, {0.5f, 0.5f, 0}, none), {0.75f, 1});
  // Along the object's normal: from (0.5, 0, 0) towards +z the side is at z = √0.75.
  const auto n = unit_mapping(IntermediateSurface::kCylinder, SecondMapping::kObjectNormal);
  const float s = std::atan2(-0.5f, -std::sqrt(0.75f)) / (2 * 3.14159265f) + 1;
  expect_st(map_point(n, {0.5f, 0, 0}, {0, 0, 1}), {s, 0.5f});
  // A normal along the axis never meets the side: the intermediate's normal instead.
  expect_st(map_point(n, {0.5f, 0.5f, 0}, {0, 1, 0}), {0.75f, 0.75f});
}

TEST(TextureMapping, SphereLongitudeAndLatitude) {
  const auto m = unit_mapping(IntermediateSurface::kSphere, SecondMapping::kCentroid);
  const glm::vec3 none{0};
  expect_st(map_point(m, {0, 0, 3}, none), {0.5f, 0.5f});
  EXPECT_FLOAT_EQ(map_point(m, {0, 2, 0}, none).y, 1);  // the poles (s has no meaning there)
  EXPECT_FLOAT_EQ(map_point(m, {0, -2, 0}, none).y, 0);
  const float r = std::sqrt(0.5f);
  expect_st(map_point(m, {r, r, 0}, none), {0.75f, 0.75f});
  // The normal ray from the centre reaches the sphere where the point's direction does.
  const auto n = unit_mapping(IntermediateSurface::kSphere, SecondMapping::kObjectNormal);
  expect_st(map_point(n, {0, 0, 0}, {1, 0, 0}), {0.75f, 0.5f});
}

TEST(TextureMapping, BoxFacesOrientedAsCubeMapFaces) {
  const auto m = unit_mapping(IntermediateSurface::kBox, SecondMapping::kIntermediateNormal);
  // On +X, GL's table takes sc = −z, tc = −y.
  expect_st(map_point(m, {1, 0.2f, -0.4f}, {}), {0.7f, 0.4f});
  // Inside, nearest +Y (sc = x, tc = z): projected straight up.
  expect_st(map_point(m, {0.2f, 0.5f, 0.1f}, {}), {0.6f, 0.55f});
  // From the centre the same point is pushed onto the face: (0.4, 1, 0.2).
  const auto c = unit_mapping(IntermediateSurface::kBox, SecondMapping::kCentroid);
  expect_st(map_point(c, {0.2f, 0.5f, 0.1f}, {}), {0.7f, 0.6f});
  // The object's normal picks the face.
  const auto n = unit_mapping(IntermediateSurface::kBox, SecondMapping::kObjectNormal);
  expect_st(map_point(n, {0.2f, 0.5f, 0.1f}, {0, 0, 1}), {0.6f, 0.25f});  // +Z: x, −y
}

TEST(TextureMapping, PlaneProjectsAcrossTheAxis) {
  auto m = unit_mapping(IntermediateSurface::kPlane, SecondMapping::kIntermediateNormal);
  m.extent = {4, 2, 1};
  expect_st(map_point(m, {1, 0.5f, 7}, {}), {0.75f, 0.75f});
}

TEST(TextureMapping, FitsAroundABox) {
  const geom::Bounds3 box{{-1, 0, -2}, {3, 4, 2}};
  const auto s = fit_mapping(IntermediateSurface::kSphere, SecondMapping::kCentroid, box);
  EXPECT_EQ(s.center, glm::vec3(1, 2, 0));
  EXPECT_FLOAT_EQ(s.radius, 0.5f * std::sqrt(16.0f + 16 + 16));
  const auto c = fit_mapping(IntermediateSurface::kCylinder, SecondMapping::kCentroid, box);
  EXPECT_FLOAT_EQ(c.radius, 0.5f * std::sqrt(32.0f));
  EXPECT_FLOAT_EQ(c.height, 4);
  EXPECT_EQ(c.extent, glm::vec3(4, 4, 4));
}

TEST(TextureMapping, MeshesGetCoordinatesWithoutSeamsOrPoleTwists) {
  const geom::Mesh sphere = geom::uv_sphere(24, 12);
  for (IntermediateSurface surface :
       {IntermediateSurface::kSphere, IntermediateSurface::kCylinder}) {
    const TextureMapping m = fit_mapping(surface, SecondMapping::kCentroid, sphere.bounds());
    const geom::Mesh mapped = with_texture_coordinates(sphere, m);
    mapped.validate();
    ASSERT_EQ(mapped.texcoords.size(), mapped.positions.size());
    EXPECT_EQ(mapped.triangle_count(), sphere.triangle_count());
    EXPECT_GT(mapped.positions.size(), sphere.positions.size());  // the seam's vertices doubled
    for (std::size_t t = 0; t < mapped.indices.size(); t += 3) {
      float lo = 2, hi = -1;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = mapped.indices[t + static_cast<std::size_t>(k)];
        lo = std::min(lo, mapped.texcoords[v].x);
        hi = std::max(hi, mapped.texcoords[v].x);
        // Each corner reads the texel its position maps to (s modulo 1), poles aside.
        const glm::vec2 want = map_point(m, mapped.positions[v], {});
        const glm::vec3 l = mapped.positions[v] - m.center;
        if (std::hypot(l.x, l.z) > 1e-4f) {
          EXPECT_NEAR(std::fmod(mapped.texcoords[v].x, 1.0f), std::fmod(want.x, 1.0f), 1e-5f);
          EXPECT_NEAR(mapped.texcoords[v].y, want.y, 1e-5f);
        }
      }
      // A slice is 1/24 of a turn; around the mapping's poles (the sphere's (0, ±1, 0)) a
      // triangle spans a quarter turn. Across the seam it would span nearly all of it.
      EXPECT_LT(hi - lo, 0.3f) << "triangle " << t / 3;
    }
  }
}

TEST(TextureMapping, BoxTrianglesKeepOneFace) {
  geom::Mesh cube = geom::color_cube();
  const TextureMapping m =
      fit_mapping(IntermediateSurface::kBox, SecondMapping::kIntermediateNormal, cube.bounds());
  const geom::Mesh mapped = with_texture_coordinates(cube, m);
  // Every face of the cube covers its square of the texture exactly: corners at 0 and 1 only.
  for (const glm::vec2& st : mapped.texcoords) {
    EXPECT_TRUE(std::abs(st.x) < 1e-5f || std::abs(st.x - 1) < 1e-5f) << st.x;
    EXPECT_TRUE(std::abs(st.y) < 1e-5f || std::abs(st.y - 1) < 1e-5f) << st.y;
  }
  // Each triangle spans half its face's texture: area ½.
  for (std::size_t t = 0; t < mapped.indices.size(); t += 3) {
    const glm::vec2 a = mapped.texcoords[mapped.indices[t]],
                    b = mapped.texcoords[mapped.indices[t + 1]],
                    c = mapped.texcoords[mapped.indices[t + 2]];
    EXPECT_NEAR(std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)), 1.0f, 1e-5f);
  }
}

}  // namespace
}  // namespace facet::shading
