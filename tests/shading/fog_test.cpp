// The fog factor's known answers in each mode, and the blend towards the fog colour.
#include "facet/shading/fog.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace facet::shading {
namespace {

TEST(Fog, LinearRunsFromStartToEnd) {
  const Fog fog{FogMode::kLinear, glm::vec3(1), 1, 2, 6};
  EXPECT_FLOAT_EQ(fog_factor(fog, 2), 1);
  EXPECT_FLOAT_EQ(fog_factor(fog, 4), 0.5f);
  EXPECT_FLOAT_EQ(fog_factor(fog, 5), 0.25f);
  EXPECT_FLOAT_EQ(fog_factor(fog, 6), 0);
  // Clamped outside [start, end].
  EXPECT_FLOAT_EQ(fog_factor(fog, 0), 1);
  EXPECT_FLOAT_EQ(fog_factor(fog, 100), 0);
}

TEST(Fog, ExponentialModes) {
  const Fog exp{FogMode::kExponential, glm::vec3(0), 0.5f};
  EXPECT_FLOAT_EQ(fog_factor(exp, 0), 1);
  EXPECT_NEAR(fog_factor(exp, 2), std::exp(-1.0f), 1e-6);
  EXPECT_NEAR(fog_factor(exp, 4), std::exp(-2.0f), 1e-6);
  const Fog exp2{FogMode::kExponentialSquared, glm::vec3(0), 0.5f};
  EXPECT_NEAR(fog_factor(exp2, 2), std::exp(-1.0f), 1e-6);
  EXPECT_NEAR(fog_factor(exp2, 4), std::exp(-4.0f), 1e-6);
  // The Gaussian falls slower near the eye and faster beyond 1/density.
  EXPECT_GT(fog_factor(exp2, 1), fog_factor(exp, 1));
  EXPECT_LT(fog_factor(exp2, 3), fog_factor(exp, 3));
  // Zero density: no fog.
  EXPECT_FLOAT_EQ(fog_factor(Fog{FogMode::kExponential, glm::vec3(0), 0}, 1e6f), 1);
}

TEST(Fog, BlendsTowardsTheFogColourAndKeepsAlpha) {
  const Fog fog{FogMode::kLinear, {0, 0, 1}, 1, 0, 4};
  const glm::vec4 c = apply_fog(fog, {1, 0, 0, 0.25f}, 1);  // f = 0.75
  EXPECT_FLOAT_EQ(c.r, 0.75f);
  EXPECT_FLOAT_EQ(c.g, 0);
  EXPECT_FLOAT_EQ(c.b, 0.25f);
  EXPECT_FLOAT_EQ(c.a, 0.25f);
}

TEST(Fog, ParsesModeNames) {
  EXPECT_EQ(parse_fog_mode("linear"), FogMode::kLinear);
  EXPECT_EQ(parse_fog_mode("exp"), FogMode::kExponential);
  EXPECT_EQ(parse_fog_mode("exp2"), FogMode::kExponentialSquared);
  EXPECT_EQ(parse_fog_mode("gaussian"), std::nullopt);
}

}  // namespace
}  // namespace facet::shading
