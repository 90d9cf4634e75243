// Shadow maps: a plane is in shadow exactly inside the occluder's projected outline, to within
// one texel of the map (at the plane), for a directional light (the outline itself) and a point
// light (the outline scaled by similar triangles); percentage-closer filtering only softens the
// outline's texel.
#include "facet/shading/shadow_map.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet::shading {
namespace {

// A horizontal square of side 2·half centred at (0, y, 0).
geom::Mesh square(float half, float y) {
  geom::Mesh m;
  m.positions = {{-half, y, -half}, {half, y, -half}, {half, y, half}, {-half, y, half}};
  m.indices = {0, 2, 1, 0, 3, 2};
  return m;
}

geom::Bounds3 bounds(const geom::Mesh& a, const geom::Mesh& b) {
  const geom::Bounds3 x = a.bounds(), y = b.bounds();
  return {glm::min(x.min, y.min), glm::max(x.max, y.max)};
}

// Every point of a grid on the plane y = 0 is lit or shadowed as the outline [−edge, edge]²
// says, except within `texel` of it.
void expect_outline(const ShadowMap& map, float edge, float texel, float extent) {
  int checked = 0;
  for (float x = -extent; x <= extent; x += 0.0173f)
    for (float z = -extent; z <= extent; z += 0.0191f) {
      const float inside = std::max(std::abs(x), std::abs(z)) - edge;  // < 0 inside
      if (std::abs(inside) <= texel) continue;
      const float v = shadow_visibility(map, {x, 0, z});
      ASSERT_EQ(v, inside < 0 ? 0.0f : 1.0f) << x << "," << z;
      ++checked;
    }
  EXPECT_GT(checked, 10000);
}

TEST(ShadowMap, DirectionalLightShadowsTheOccludersOutline) {
  const geom::Mesh occluder = square(0.5f, 1), floor = square(2, 0);
  const ShadowCaster casters[] = {{&occluder}, {&floor}};
  glm::mat4 view, projection;
  light_camera(Light::from_direction({0, 1, 0}), bounds(occluder, floor), view, projection);
  const ShadowMap map = render_shadow_map(casters, view, projection, 256, ShadowFilter::kNearest);
  // The orthographic view spans twice the box's radius over 256 texels.
  const float radius = 0.5f * std::sqrt(4.0f * 4 + 1 + 4 * 4);
  expect_outline(map, 0.5f, 2 * radius / 256, 1.9f);
}

TEST(ShadowMap, PointLightShadowsTheOutlineScaledBySimilarTriangles) {
  // Light at height 8, occluder at 4: its shadow on the floor is twice its size.
  const geom::Mesh occluder = square(0.5f, 4), floor = square(3, 0);
  const ShadowCaster casters[] = {{&occluder}, {&floor}};
  glm::mat4 view, projection;
  const geom::Bounds3 box = bounds(occluder, floor);
  light_camera(Light::at_point({0, 8, 0}), box, view, projection);
  const ShadowMap map =
      render_shadow_map(casters, view, projection, 512, ShadowFilter::kNearest, 0.0005f);
  // A texel at the floor: the frustum's width there over 512.
  const float half_angle = std::asin(0.5f * glm::length(box.max - box.min) / 6);
  const float texel = 2 * 8 * std::tan(half_angle) / 512;
  expect_outline(map, 1.0f, texel, 2.9f);
}

TEST(ShadowMap, PercentageCloserFilteringSoftensOnlyTheOutline) {
  const geom::Mesh occluder = square(0.5f, 1), floor = square(2, 0);
  const ShadowCaster casters[] = {{&occluder}, {&floor}};
  glm::mat4 view, projection;
  light_camera(Light::from_direction({0, 1, 0}), bounds(occluder, floor), view, projection);
  const ShadowMap map =
      render_shadow_map(casters, view, projection, 256, ShadowFilter::kPercentageCloser);
  const float radius = 0.5f * std::sqrt(4.0f * 4 + 1 + 4 * 4), texel = 2 * radius / 256;
  expect_outline(map, 0.5f, 1.5f * texel, 1.9f);
  // Across the edge at x = 0.5 the visibility rises from 0 to 1 without steps back.
  float last = 0;
  int between = 0;
  for (float x = 0.4f; x <= 0.6f; x += texel / 8) {
    const float v = shadow_visibility(map, {x, 0, 0.1f});
    EXPECT_GE(v, last - 1e-6f);
    between += v > 0.01f && v < 0.99f;
    last = v;
  }
  EXPECT_GT(between, 4);
  EXPECT_EQ(last, 1);
}

TEST(ShadowMap, PointsOutsideTheLightsViewAreLit) {
  const geom::Mesh occluder = square(0.5f, 1);
  const ShadowCaster casters[] = {{&occluder}};
  glm::mat4 view, projection;
  light_camera(Light::from_direction({0, 1, 0}), occluder.bounds(), view, projection);
  const ShadowMap map = render_shadow_map(casters, view, projection, 64, ShadowFilter::kNearest);
  EXPECT_EQ(shadow_visibility(map, {0, 0, 0}), 0);
  EXPECT_EQ(shadow_visibility(map, {5, 0, 0}), 1);  // beside the map
  EXPECT_EQ(shadow_visibility(map, {0, 2, 0}), 1);  // above the occluder
}

TEST(ShadowMap, RefusesWhatItCannotDo) {
  const geom::Mesh occluder = square(0.5f, 1);
  const ShadowCaster casters[] = {{&occluder}};
  glm::mat4 view, projection;
  EXPECT_THROW(light_camera(Light::at_point({0, 1, 0}), occluder.bounds(), view, projection),
               Error);
  light_camera(Light::from_direction({0, 1, 0}), occluder.bounds(), view, projection);
  EXPECT_THROW(render_shadow_map(casters, view, projection, 8, ShadowFilter::kNearest), Error);
  EXPECT_THROW(render_shadow_map(casters, view, projection, 64, ShadowFilter::kNearest, -1), Error);
}

}  // namespace
}  // namespace facet::shading
