#include "facet/core/color_convert.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

std::vector<double> convert(ColorModel from, ColorModel to, std::vector<double> v,
                            Trace* trace = nullptr) {
  return convert_color(from, to, v, trace);
}

TEST(ColorConvert, NamesParseBack) {
  for (ColorModel m : all_color_models()) {
    EXPECT_EQ(parse_color_model(to_string(m)), m);
    EXPECT_FALSE(component_names(m).empty());
  }
  EXPECT_EQ(parse_color_model("HSV"), std::nullopt);
  EXPECT_EQ(parse_color_model("hsb"), std::nullopt);
  EXPECT_EQ(component_names(ColorModel::kCmyk).size(), 4u);
}

TEST(ColorConvert, KnownValuesAcrossTheTree) {
  auto hsv = convert(ColorModel::kRgb, ColorModel::kHsv, {1, 0, 0});
  EXPECT_EQ(hsv, (std::vector<double>{0, 1, 1}));
  // HSV → HLS goes through RGB.
  auto hls = convert(ColorModel::kHsv, ColorModel::kHls, {120, 1, 1});
  EXPECT_NEAR(hls[0], 120, 1e-12);
  EXPECT_NEAR(hls[1], 0.5, 1e-12);
  EXPECT_NEAR(hls[2], 1, 1e-12);
  auto xyz = convert(ColorModel::kRgb, ColorModel::kXyz, {1, 1, 1});
  EXPECT_NEAR(xyz[0], 0.9505, 1e-4);
  EXPECT_NEAR(xyz[1], 1.0, 1e-12);
  EXPECT_NEAR(xyz[2], 1.089, 1e-3);
  auto lab = convert(ColorModel::kCmyk, ColorModel::kLab, {0, 0, 0, 0});  // white paper
  EXPECT_NEAR(lab[0], 100, 1e-9);
  EXPECT_NEAR(lab[1], 0, 1e-9);
}

TEST(ColorConvert, EveryPairRoundTrips) {
  const std::vector<std::vector<double>> rgbs = {
      {0.2, 0.4, 0.6}, {1, 0, 0}, {0.9, 0.9, 0.1}, {0.05, 0.5, 0.3}, {0.7, 0.7, 0.7}};
  for (const auto& rgb : rgbs) {
    for (ColorModel a : all_color_models()) {
      const auto va = convert(ColorModel::kRgb, a, rgb);
      for (ColorModel b : all_color_models()) {
        const auto vb = convert(a, b, va);
        const auto back = convert(b, ColorModel::kRgb, vb);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(back[i], rgb[i], 1e-9) << to_string(a) << " -> " << to_string(b);
        }
      }
    }
  }
}

TEST(ColorConvert, RoutesAlongTheTree) {
  Trace trace;
  convert(ColorModel::kXyz, ColorModel::kLab, {0.5, 0.5, 0.5}, &trace);
  for (const TraceStep& s : trace.steps()) {
    EXPECT_NE(s.label, "encode") << "XYZ -> Lab must not pass through RGB";
    EXPECT_NE(s.label, "linear rgb");
  }
  Trace via_rgb;
  convert(ColorModel::kHsv, ColorModel::kXyz, {0, 1, 1}, &via_rgb);
  std::vector<std::string> labels;
  for (const TraceStep& s : via_rgb.steps()) labels.push_back(s.label);
  ASSERT_GE(labels.size(), 3u);
  EXPECT_NE(std::find(labels.begin(), labels.end(), "decode"), labels.end());
  EXPECT_EQ(labels.back(), "xyz");
}

void expect_argument_error(ColorModel m, std::vector<double> v, const std::string& needle) {
  try {
    convert(m, ColorModel::kRgb, v);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(ColorConvert, ValidatesInputs) {
  expect_argument_error(ColorModel::kRgb, {1, 2}, "rgb takes 3 components, got 2");
  expect_argument_error(ColorModel::kCmyk, {0, 0, 0}, "cmyk takes 4 components");
  expect_argument_error(ColorModel::kRgb, {0, 1.5, 0}, "rgb component G = 1.5: must be in [0, 1]");
  expect_argument_error(ColorModel::kHsv, {400, 1, 1}, "hsv component H = 400");
  expect_argument_error(ColorModel::kHls, {0, -0.1, 1}, "hls component L = -0.1");
  expect_argument_error(ColorModel::kLab, {101, 0, 0}, "lab component L = 101");
  expect_argument_error(ColorModel::kXyz, {-1, 0, 0}, "xyz component X = -1");
  expect_argument_error(ColorModel::kRgb, {std::nan(""), 0, 0}, "must be finite");
}

}  // namespace
}  // namespace facet
