#include "facet/core/color_models.hpp"

#include <gtest/gtest.h>

#include "support/matrix_near.hpp"

namespace facet {
namespace {

// Conversions are a few multiplications and divisions in double: round trips agree to well below
// 1e-12 of full scale.
constexpr double kEps = 1e-12;

using testing::expect_near3;

TEST(ColorModels, HsvKnownValues) {
  expect_near3(rgb_to_hsv({1, 0, 0}), {0, 1, 1}, kEps);
  expect_near3(rgb_to_hsv({1, 1, 0}), {60, 1, 1}, kEps);
  expect_near3(rgb_to_hsv({0, 1, 0}), {120, 1, 1}, kEps);
  expect_near3(rgb_to_hsv({0, 1, 1}), {180, 1, 1}, kEps);
  expect_near3(rgb_to_hsv({0, 0, 1}), {240, 1, 1}, kEps);
  expect_near3(rgb_to_hsv({1, 0, 1}), {300, 1, 1}, kEps);
  expect_near3(rgb_to_hsv({0.5, 0.5, 0.5}), {0, 0, 0.5}, kEps);
  expect_near3(rgb_to_hsv({0, 0, 0}), {0, 0, 0}, kEps);
  // (0.2, 0.4, 0.6): max B, Δ = 0.4, H = 60·(4 + (0.2 − 0.4)/0.4) = 210.
  expect_near3(rgb_to_hsv({0.2, 0.4, 0.6}), {210, 2.0 / 3.0, 0.6}, kEps);
  expect_near3(hsv_to_rgb({0, 1, 1}), {1, 0, 0}, kEps);
  expect_near3(hsv_to_rgb({360, 1, 1}), {1, 0, 0}, kEps);
  expect_near3(hsv_to_rgb({210, 2.0 / 3.0, 0.6}), {0.2, 0.4, 0.6}, kEps);
}

TEST(ColorModels, HlsKnownValues) {
  expect_near3(rgb_to_hls({1, 0, 0}), {0, 0.5, 1}, kEps);
  expect_near3(rgb_to_hls({1, 1, 1}), {0, 1, 0}, kEps);
  expect_near3(rgb_to_hls({0, 0, 0}), {0, 0, 0}, kEps);
  // (0.2, 0.4, 0.6): L = 0.4 ≤ ½, S = 0.4 / 0.8 = 0.5.
  expect_near3(rgb_to_hls({0.2, 0.4, 0.6}), {210, 0.4, 0.5}, kEps);
  // (1, 0.8, 0.6): L = 0.8 > ½, S = 0.4 / (2 − 1.6) = 1, H = 60·(0.2/0.4) = 30.
  expect_near3(rgb_to_hls({1, 0.8, 0.6}), {30, 0.8, 1}, kEps);
  expect_near3(hls_to_rgb({120, 0.5, 1}), {0, 1, 0}, kEps);
  expect_near3(hls_to_rgb({30, 0.8, 1}), {1, 0.8, 0.6}, kEps);
}

TEST(ColorModels, CmyAndCmyk) {
  expect_near3(rgb_to_cmy({1, 0, 0}), {0, 1, 1}, kEps);
  expect_near3(cmy_to_rgb({0, 1, 1}), {1, 0, 0}, kEps);
  const glm::dvec4 k = rgb_to_cmyk({0.2, 0.4, 0.6});
  // CMY = (0.8, 0.6, 0.4), K = 0.4, rescaled by 1/(1 − K).
  EXPECT_NEAR(k.x, 0.4 / 0.6, kEps);
  EXPECT_NEAR(k.y, 0.2 / 0.6, kEps);
  EXPECT_NEAR(k.z, 0, kEps);
  EXPECT_NEAR(k.w, 0.4, kEps);
  const glm::dvec4 black = rgb_to_cmyk({0, 0, 0});
  EXPECT_EQ(black, glm::dvec4(0, 0, 0, 1));
  expect_near3(cmyk_to_rgb({0, 0, 0, 1}), {0, 0, 0}, kEps);
}

TEST(ColorModels, YiqKnownValues) {
  expect_near3(rgb_to_yiq({1, 1, 1}), {1, 0, 0}, kEps);  // the I and Q rows sum to zero
  expect_near3(rgb_to_yiq({1, 0, 0}), {0.299, 0.596, 0.212}, kEps);
  expect_near3(yiq_to_rgb({0.299, 0.596, 0.212}), {1, 0, 0}, 1e-9);
}

TEST(ColorModels, RoundTripsOverADenseGrid) {
  constexpr int kSteps = 24;
  for (int r = 0; r <= kSteps; ++r) {
    for (int g = 0; g <= kSteps; ++g) {
      for (int b = 0; b <= kSteps; ++b) {
        const glm::dvec3 c{double(r) / kSteps, double(g) / kSteps, double(b) / kSteps};
        const glm::dvec3 hsv = rgb_to_hsv(c);
        ASSERT_GE(hsv.x, 0);
        ASSERT_LT(hsv.x, 360);
        expect_near3(hsv_to_rgb(hsv), c, kEps);
        expect_near3(hls_to_rgb(rgb_to_hls(c)), c, kEps);
        expect_near3(cmy_to_rgb(rgb_to_cmy(c)), c, kEps);
        expect_near3(cmyk_to_rgb(rgb_to_cmyk(c)), c, kEps);
        expect_near3(yiq_to_rgb(rgb_to_yiq(c)), c, 1e-9);
        if (::testing::Test::HasFailure()) FAIL() << "at rgb " << c.r << " " << c.g << " " << c.b;
      }
    }
  }
}

TEST(ColorModels, TracesRecordTheWorkedSolution) {
  Trace trace;
  rgb_to_hsv({0.2, 0.4, 0.6}, &trace);
  const std::string text = trace.to_text();
  EXPECT_NE(text.find("max: largest of R, G, B  [max = 0.6]"), std::string::npos) << text;
  EXPECT_NE(text.find("min: smallest of R, G, B  [min = 0.2]"), std::string::npos) << text;
  EXPECT_NE(text.find("delta = 0.4"), std::string::npos) << text;
  EXPECT_NE(text.find("sector: B is the maximum"), std::string::npos) << text;
  EXPECT_NE(text.find("H = 210"), std::string::npos) << text;
  Trace grey;
  rgb_to_hsv({0.3, 0.3, 0.3}, &grey);
  EXPECT_NE(grey.to_text().find("hue is undefined"), std::string::npos);
}

}  // namespace
}  // namespace facet
