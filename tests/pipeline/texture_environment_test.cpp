// The fixed-function texture functions, entry by entry against GL 1.5's tables 3.22 and 3.23.
#include "facet/pipeline/texture_environment.hpp"

#include <gtest/gtest.h>

namespace facet::pipeline {
namespace {

constexpr glm::vec4 kCf{0.5f, 0.25f, 1.0f, 0.5f};
constexpr glm::vec4 kCc{1.0f, 0.0f, 0.5f, 1.0f};

glm::vec4 apply(TextureFunction f, TextureFormat format, glm::vec4 ct) {
  return apply_texture_function(f, format, kCf, ct, kCc);
}

TEST(TextureEnvironment, RgbaTexels) {
  const glm::vec4 ct{0.5f, 1.0f, 0.0f, 0.25f};
  using F = TextureFunction;
  const auto rgba = TextureFormat::kRgba8;
  EXPECT_EQ(apply(F::kReplace, rgba, ct), ct);
  EXPECT_EQ(apply(F::kModulate, rgba, ct), glm::vec4(0.25f, 0.25f, 0, 0.125f));
  // DECAL: Cf(1 − At) + Ct·At, Af.
  EXPECT_EQ(apply(F::kDecal, rgba, ct), glm::vec4(0.5f, 0.4375f, 0.75f, 0.5f));
  // BLEND: Cf(1 − Ct) + Cc·Ct, Af·At.
  EXPECT_EQ(apply(F::kBlend, rgba, ct), glm::vec4(0.75f, 0, 1, 0.125f));
  EXPECT_EQ(apply(F::kAdd, rgba, ct), glm::vec4(1, 1, 1, 0.125f));
}

TEST(TextureEnvironment, RgbTexelsKeepTheFragmentsAlpha) {
  const glm::vec4 ct{0.5f, 1.0f, 0.0f, 1.0f};
  using F = TextureFunction;
  const auto rgb = TextureFormat::kRgb8;
  EXPECT_EQ(apply(F::kReplace, rgb, ct), glm::vec4(0.5f, 1, 0, 0.5f));
  EXPECT_EQ(apply(F::kModulate, rgb, ct), glm::vec4(0.25f, 0.25f, 0, 0.5f));
  EXPECT_EQ(apply(F::kDecal, rgb, ct), glm::vec4(0.5f, 1, 0, 0.5f));
  EXPECT_EQ(apply(F::kAdd, rgb, ct), glm::vec4(1, 1, 1, 0.5f));
}

TEST(TextureEnvironment, LuminanceTexels) {
  const glm::vec4 lt{0.5f, 0.5f, 0.5f, 1.0f}, lat{0.5f, 0.5f, 0.5f, 0.5f};
  using F = TextureFunction;
  EXPECT_EQ(apply(F::kReplace, TextureFormat::kL8, lt), glm::vec4(0.5f, 0.5f, 0.5f, 0.5f));
  EXPECT_EQ(apply(F::kReplace, TextureFormat::kLa8, lat), lat);
  EXPECT_EQ(apply(F::kModulate, TextureFormat::kL8, lt), glm::vec4(0.25f, 0.125f, 0.5f, 0.5f));
  EXPECT_EQ(apply(F::kModulate, TextureFormat::kLa8, lat), glm::vec4(0.25f, 0.125f, 0.5f, 0.25f));
  EXPECT_EQ(apply(F::kDecal, TextureFormat::kLa8, lat), kCf);  // undefined in GL: Cf
  EXPECT_EQ(apply(F::kBlend, TextureFormat::kL8, lt), glm::vec4(0.75f, 0.125f, 0.75f, 0.5f));
}

}  // namespace
}  // namespace facet::pipeline
