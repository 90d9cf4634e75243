// The lighting equation against the answers the texts give: a Lambertian surface lit head-on
// reflects kd·Id and cos θ of it at an angle; the highlight peaks in the mirror direction for
// Phong and Blinn–Phong alike; attenuation halves the light where its coefficients say; spots cut
// off at their angle; no highlight from behind; lights fixed by the model-view matrix.
#include "facet/shading/lighting.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace facet::shading {
namespace {

constexpr float kTol = 1e-6f;

void expect_near(glm::vec3 a, glm::vec3 b, float tol = kTol) {
  EXPECT_NEAR(a.r, b.r, tol);
  EXPECT_NEAR(a.g, b.g, tol);
  EXPECT_NEAR(a.b, b.b, tol);
}

Material diffuse_only(glm::vec3 kd) {
  Material m;
  m.ambient = glm::vec3(0);
  m.diffuse = kd;
  return m;
}

TEST(Lighting, LambertianSurfaceHeadOnReflectsKdId) {
  const LightingModel model{.global_ambient = glm::vec3(0)};
  const Light light = Light::from_direction({0, 0, 1}, {0.9f, 0.6f, 0.3f});
  const Material m = diffuse_only({0.5f, 0.25f, 1});
  const glm::vec4 c = illuminate(model, std::span(&light, 1), m, {0, 0, -5}, {0, 0, 1});
  expect_near(glm::vec3(c), {0.45f, 0.15f, 0.3f});
  EXPECT_EQ(c.a, 1);
  // At 60° from the normal, cos 60° = ½ of it.
  const Light slanted =
      Light::from_direction({std::sin(glm::radians(60.0f)), 0, 0.5f}, {0.9f, 0.6f, 0.3f});
  expect_near(light_contribution(model, slanted, m, {0, 0, -5}, {0, 0, 1}),
              glm::vec3(0.225f, 0.075f, 0.15f));
  // From behind: nothing.
  const Light behind = Light::from_direction({0, 0, -1});
  expect_near(light_contribution(model, behind, m, {0, 0, -5}, {0, 0, 1}), glm::vec3(0));
}

TEST(Lighting, EmissionAndAmbientTerms) {
  const LightingModel model{.global_ambient = glm::vec3(0.5f)};
  Material m;
  m.ambient = {0.2f, 0.4f, 0.6f};
  m.diffuse = glm::vec3(0);
  m.emission = {0.1f, 0, 0};
  Light light = Light::from_direction({0, 0, -1});  // behind: only its ambient counts
  light.ambient = glm::vec3(0.5f);
  const glm::vec4 c = illuminate(model, std::span(&light, 1), m, {0, 0, -1}, {0, 0, 1});
  expect_near(glm::vec3(c), {0.1f + 0.1f + 0.1f, 0.2f + 0.2f, 0.3f + 0.3f});
  // The sum is clamped.
  m.emission = glm::vec3(2);
  EXPECT_EQ(glm::vec3(illuminate(model, std::span(&light, 1), m, {0, 0, -1}, {0, 0, 1})),
            glm::vec3(1));
}

// The view direction, among many around the normal, that gets the brightest highlight.
glm::vec3 brightest_view(ReflectionModel reflection, glm::vec3 towards_light, glm::vec3 n) {
  const LightingModel model{
      .global_ambient = glm::vec3(0), .local_viewer = true, .reflection = reflection};
  const Light light = Light::from_direction(towards_light);
  Material m;
  m.ambient = m.diffuse = glm::vec3(0);
  m.specular = glm::vec3(1);
  m.shininess = 60;
  float best = -1;
  glm::vec3 best_v{0};
  for (int i = 0; i <= 360; ++i) {
    for (int j = 0; j <= 90; ++j) {
      const float phi = glm::radians(float(i)), theta = glm::radians(float(j) * 0.5f + 0.5f);
      glm::vec3 v{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                  std::cos(theta)};
      // The surface point, seen from the eye at the origin along −v.
      const float spec = light_contribution(model, light, m, -7.0f * v, n).r;
      if (spec > best) best = spec, best_v = v;
    }
  }
  return best_v;
}

TEST(Lighting, HighlightPeaksInTheMirrorDirection) {
  const glm::vec3 n{0, 0, 1};
  const glm::vec3 l = glm::normalize(glm::vec3(0.5f, -0.3f, 0.8f));
  const glm::vec3 r = 2 * glm::dot(l, n) * n - l;
  for (ReflectionModel model : {ReflectionModel::kPhong, ReflectionModel::kBlinnPhong}) {
    const glm::vec3 v = brightest_view(model, l, n);
    // Within the search grid's step (half a degree in θ, one degree in φ).
    EXPECT_GT(glm::dot(v, r), std::cos(glm::radians(1.0f))) << int(model);
  }
}

TEST(Lighting, PhongAndBlinnPhongExponents) {
  // The light along the normal and the viewer 10° off it: v·r = cos 10° (Phong) but n·h = cos 5°
  // (Blinn–Phong, h halfway between), so Blinn–Phong's highlight is the wider one.
  const glm::vec3 n{0, 0, 1};
  const Light light = Light::from_direction({0, 0, 1});
  Material m;
  m.ambient = m.diffuse = glm::vec3(0);
  m.specular = glm::vec3(1);
  const float angle = glm::radians(10.0f);
  const glm::vec3 v{std::sin(angle), 0, std::cos(angle)};
  LightingModel phong{
      .global_ambient = glm::vec3(0), .local_viewer = true, .reflection = ReflectionModel::kPhong};
  LightingModel blinn = phong;
  blinn.reflection = ReflectionModel::kBlinnPhong;
  m.shininess = 20;
  const float p = light_contribution(phong, light, m, -v, n).r;
  EXPECT_NEAR(p, std::pow(std::cos(angle), 20.0f), 1e-5f);
  const float b = light_contribution(blinn, light, m, -v, n).r;
  EXPECT_NEAR(b, std::pow(std::cos(angle / 2), 20.0f), 1e-5f);
  // The infinite viewer looks along +z whatever the point.
  const LightingModel infinite{.global_ambient = glm::vec3(0), .local_viewer = false};
  EXPECT_NEAR(light_contribution(infinite, light, m, {3, -2, -4}, n).r, 1, kTol);
}

TEST(Lighting, AttenuationHalvesWhereTheCoefficientsSay) {
  const LightingModel model{.global_ambient = glm::vec3(0)};
  const Material m = diffuse_only(glm::vec3(1));
  Light light = Light::at_point({0, 0, 0});
  const glm::vec3 p{0, 0, -4}, n{0, 0, 1};
  const float full = light_contribution(model, light, m, p, n).r;
  EXPECT_NEAR(full, 1, kTol);
  light.linear_attenuation = 0.25f;  // 1 / (1 + 0.25 · 4) = ½
  EXPECT_NEAR(light_contribution(model, light, m, p, n).r, 0.5f, kTol);
  light.linear_attenuation = 0;
  light.quadratic_attenuation = 1.0f / 16;  // 1 / (1 + 16 / 16) = ½
  EXPECT_NEAR(light_contribution(model, light, m, p, n).r, 0.5f, kTol);
  // Directional lights are not attenuated.
  Light sun = Light::from_direction({0, 0, 1});
  sun.linear_attenuation = 5;
  EXPECT_NEAR(light_contribution(model, sun, m, p, n).r, 1, kTol);
}

TEST(Lighting, SpotlightsCutOffAndFallOff) {
  const LightingModel model{.global_ambient = glm::vec3(0)};
  const Material m = diffuse_only(glm::vec3(1));
  Light spot = Light::at_point({0, 0, 0});
  spot.spot_direction = {0, 0, -1};
  spot.spot_cutoff = 30;
  spot.spot_exponent = 2;
  // Along the axis: full; 20° off: cos²20° times the Lambert factor; 40° off: dark.
  const glm::vec3 n{0, 0, 1};
  EXPECT_NEAR(light_contribution(model, spot, m, {0, 0, -3}, n).r, 1, kTol);
  const float a = glm::radians(20.0f);
  const glm::vec3 p20 = 3.0f * glm::vec3(std::sin(a), 0, -std::cos(a));
  EXPECT_NEAR(light_contribution(model, spot, m, p20, n).r,
              std::pow(std::cos(a), 2.0f) * std::cos(a), 1e-5f);
  const float b = glm::radians(40.0f);
  EXPECT_EQ(light_contribution(model, spot, m, 3.0f * glm::vec3(std::sin(b), 0, -std::cos(b)), n),
            glm::vec3(0));
}

TEST(Lighting, NoHighlightFromBehindTheSurface) {
  // v·r > 0 can happen with l·n < 0; the highlight must still be zero.
  const LightingModel model{
      .global_ambient = glm::vec3(0), .local_viewer = true, .reflection = ReflectionModel::kPhong};
  Material m;
  m.ambient = m.diffuse = glm::vec3(0);
  m.specular = glm::vec3(1);
  m.shininess = 1;
  const Light light = Light::from_direction({0.3f, 0, -1});
  EXPECT_EQ(light_contribution(model, light, m, {0.2f, 0, -1}, {0, 0, 1}), glm::vec3(0));
}

TEST(Lighting, LightsAreFixedByTheModelViewWhenSet) {
  // Rotating 90° about y carries a light shining from +z to shining from +x, and a point light
  // at (0, 0, 2) to (2, 0, 0); the spot direction turns with it.
  const glm::mat4 turn = glm::rotate(glm::mat4(1), glm::radians(90.0f), glm::vec3(0, 1, 0));
  const Light sun = to_eye(Light::from_direction({0, 0, 1}), turn);
  EXPECT_NEAR(sun.position.x, 1, kTol);
  EXPECT_NEAR(sun.position.z, 0, kTol);
  EXPECT_EQ(sun.position.w, 0);
  Light lamp = Light::at_point({0, 0, 2});
  lamp.spot_direction = {0, 0, -1};
  const Light moved = to_eye(lamp, glm::translate(glm::mat4(1), {0, 1, 0}) * turn);
  EXPECT_NEAR(moved.position.x, 2, kTol);
  EXPECT_NEAR(moved.position.y, 1, kTol);
  EXPECT_NEAR(moved.spot_direction.x, -1, kTol);  // translation does not turn directions
  EXPECT_NEAR(moved.spot_direction.z, 0, kTol);
}

TEST(Lighting, EightLightsAdd) {
  const LightingModel model{.global_ambient = glm::vec3(0)};
  const Material m = diffuse_only(glm::vec3(1));
  std::vector<Light> lights(8, Light::from_direction({0, 0, 1}, glm::vec3(0.1f)));
  EXPECT_NEAR(illuminate(model, lights, m, {0, 0, -1}, {0, 0, 1}).r, 0.8f, 1e-5f);
}

}  // namespace
}  // namespace facet::shading
