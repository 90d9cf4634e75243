// Environment mapping: the reflection vector, GL's sphere-map coordinates, the normalization
// cube map, and a mirror that shows exactly the cube map's texel in the reflected direction.
#include "facet/shading/environment_mapping.hpp"

#include <random>

#include <gtest/gtest.h>

#include "facet/pipeline/cube_map.hpp"

namespace facet::shading {
namespace {

TEST(EnvironmentMapping, ReflectionMirrorsTheViewAboutTheNormal) {
  EXPECT_EQ(reflection_direction({0, 0, 1}, {0, 0, 1}), glm::vec3(0, 0, 1));
  const glm::vec3 v = glm::normalize(glm::vec3(1, 0, 1));
  const glm::vec3 r = reflection_direction({0, 0, 1}, v);
  EXPECT_NEAR(r.x, -v.x, 1e-6f);
  EXPECT_NEAR(r.z, v.z, 1e-6f);
  EXPECT_NEAR(glm::length(r), 1, 1e-6f);
}

TEST(EnvironmentMapping, SphereMapCoordinatesAsGlDefinesThem) {
  // Straight back towards the viewer: the map's centre; the silhouette directions reach its
  // rim at radius ½ (m = 2√2 for r = (1, 0, 0)).
  EXPECT_EQ(sphere_map_coordinates({0, 0, 1}), glm::vec2(0.5f, 0.5f));
  const glm::vec2 side = sphere_map_coordinates({1, 0, 0});
  EXPECT_NEAR(side.x, 0.5f + 1 / (2 * std::sqrt(2.0f)), 1e-6f);
  EXPECT_NEAR(side.y, 0.5f, 1e-6f);
  const glm::vec2 up = sphere_map_coordinates({0, 0.6f, 0.8f});
  EXPECT_NEAR(up.y, 0.5f + 0.6f / (2 * std::sqrt(0.36f + 3.24f)), 1e-6f);
}

TEST(EnvironmentMapping, SphereMapDirectionsInvertTheCoordinates) {
  EXPECT_EQ(sphere_map_direction({0.5f, 0.5f}), glm::vec3(0, 0, 1));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.02f, 0.98f);
  int tried = 0;
  while (tried < 500) {
    const glm::vec2 st{u(rng), u(rng)};
    if (glm::length(st - 0.5f) > 0.48f) continue;  // the disc, short of its rim
    ++tried;
    const glm::vec3 r = sphere_map_direction(st);
    EXPECT_NEAR(glm::length(r), 1, 1e-5f);
    const glm::vec2 back = sphere_map_coordinates(r);
    EXPECT_NEAR(back.x, st.x, 2e-5f);
    EXPECT_NEAR(back.y, st.y, 2e-5f);
  }
  // Beyond the rim: the rim's direction, straight away from the viewer.
  const glm::vec3 beyond = sphere_map_direction({1, 0.5f});
  EXPECT_NEAR(beyond.z, -1, 1e-6f);
}

TEST(EnvironmentMapping, NormalizationCubeMapHoldsUnitDirections) {
  const pipeline::Texture cube = normalization_cube_map(16);
  pipeline::Sampler s;
  s.min_filter = s.mag_filter = pipeline::TextureFilter::kNearest;
  std::mt19937 rng(3);
  std::normal_distribution<float> n;
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 d{n(rng), n(rng), n(rng)};
    const glm::vec3 texel = glm::vec3(pipeline::texture_cube_lod(cube, s, d, 0)) * 2.0f - 1.0f;
    // Within a texel's angle (a face spans 90° over 16 texels) plus 8-bit rounding.
    EXPECT_GT(glm::dot(glm::normalize(texel), glm::normalize(d)), std::cos(0.11f));
    EXPECT_NEAR(glm::length(texel), 1, 0.01f);
  }
}

TEST(EnvironmentMapping, AMirrorShowsTheTexelInTheReflectedDirection) {
  // A cube map of six flat colours; a full mirror facing the eye (normal +z in eye space, the
  // view straight on) reflects the +z direction: with the identity eye-to-world, the +Z face.
  auto cube = std::make_shared<pipeline::Texture>(pipeline::TextureTarget::kCubeMap,
                                                  pipeline::TextureFormat::kRgb8);
  for (int f = 0; f < pipeline::kCubeFaces; ++f) {
    const std::uint8_t c[3] = {static_cast<std::uint8_t>(40 * f), 10, 200};
    cube->set_image(0, 1, 1, 1, std::span<const std::uint8_t>(c, 3),
                    static_cast<pipeline::CubeFace>(f));
  }
  Environment e;
  e.cube = cube;
  e.reflectivity = 1;
  const glm::vec4 c = environment_color(e, {1, 1, 1, 1}, {0, 0, 1}, {0, 0, 1}, {}, {});
  EXPECT_FLOAT_EQ(c.r, 160 / 255.0f);  // face 4, +Z
  // Seen at 45° from +x, the reflection leaves towards −x: face 1.
  const glm::vec4 side =
      environment_color(e, {1, 1, 1, 1}, {0, 0, 1}, glm::normalize(glm::vec3(1, 0, 1)), {}, {});
  EXPECT_FLOAT_EQ(side.r, 40 / 255.0f);
  // Half reflective: the mean of the lit colour and the environment.
  e.reflectivity = 0.5f;
  EXPECT_FLOAT_EQ(environment_color(e, {1, 1, 1, 1}, {0, 0, 1}, {0, 0, 1}, {}, {}).r,
                  0.5f + 0.5f * 160 / 255.0f);
  // Refraction straight through the surface looks along −z: face 5, weighted by 1 − F₀.
  e.reflectivity = 1;
  e.refraction_ratio = 1 / 1.5f;
  const float f0 = std::pow((1 - e.refraction_ratio) / (1 + e.refraction_ratio), 2.0f);
  EXPECT_NEAR(environment_color(e, {0, 0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {}, {}).r,
              f0 * 160 / 255.0f + (1 - f0) * 200 / 255.0f, 1e-5f);
}

}  // namespace
}  // namespace facet::shading
