// The worked examples of the seeds through `facet trace transform|project|view --json`.
#include <cmath>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"

namespace facet::cli {
namespace {

using testing::run_json;
using testing::status_of;

void expect_points(const nlohmann::json& got, const std::vector<std::vector<double>>& want,
                   double eps) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got[i].size(), want[i].size());
    for (std::size_t j = 0; j < want[i].size(); ++j) {
      EXPECT_NEAR(got[i][j].get<double>(), want[i][j], eps) << "point " << i << " coord " << j;
    }
  }
}

TEST(TraceTransform, ScaledTriangle) {
  const auto j = run_json({"trace", "transform", "--points", "4,5 8,10 8,2", "--op", "scale 2 3"});
  expect_points(j["points"], {{8, 15}, {16, 30}, {16, 6}}, 1e-12);
  expect_points(j["matrix"], {{2, 0, 0}, {0, 3, 0}, {0, 0, 1}}, 0);
  EXPECT_EQ(j["steps"].size(), 1u);
  EXPECT_EQ(j["steps"][0]["op"], "scale 2 3");
}

TEST(TraceTransform, MagnifyAndRotateInRowConvention) {
  const auto j = run_json({"trace", "transform", "--points", "0,0 1,1 5,2", "--op", "scale 2 2",
                           "--op", "rotate 45", "--convention", "row"});
  const double r = std::sqrt(2.0);
  // The exam guide's S·R in row form: [2cos45 2sin45 0; −2sin45 2cos45 0; 0 0 1].
  expect_points(j["matrix"], {{r, r, 0}, {-r, r, 0}, {0, 0, 1}}, 1e-12);
  expect_points(j["points"], {{0, 0}, {0, 2 * r}, {3 * r, 7 * r}}, 1e-12);
  // Each step is printed transposed too.
  expect_points(j["steps"][1]["matrix"], {{r / 2, r / 2, 0}, {-r / 2, r / 2, 0}, {0, 0, 1}}, 1e-12);
}

TEST(TraceTransform, ComposedTranslations) {
  const auto j = run_json({"trace", "transform", "--points", "2,1", "--op", "translate -1 2",
                           "--op", "translate 1 -1"});
  expect_points(j["points"], {{2, 2}}, 1e-12);
  expect_points(j["matrix"], {{1, 0, 0}, {0, 1, 1}, {0, 0, 1}}, 1e-12);
}

TEST(TraceTransform, RotationOntoTheXAxisAndAboutAFixedPoint) {
  const double deg = std::atan2(3.0, 2.0) * 180 / std::numbers::pi;
  auto j =
      run_json({"trace", "transform", "--points", "2,3", "--op", "rotate " + std::to_string(-deg)});
  expect_points(j["points"], {{std::sqrt(13.0), 0}}, 1e-6);
  j = run_json(
      {"trace", "transform", "--points", "0,0 0,10 10,10 10,0", "--op", "rotate 45 about 10,10"});
  const double h = 10 / std::sqrt(2.0);
  expect_points(j["points"], {{10, 10 - 2 * h}, {10 - h, 10 - h}, {10, 10}, {10 + h, 10 - h}},
                1e-9);
}

TEST(TraceTransform, ThreeDimensionsAndEveryOperation) {
  auto j = run_json({"trace", "transform", "--dim", "3", "--points", "1,0,0", "--op",
                     "rotate 90 axis 1,1,0 1,1,2", "--op", "translate 0 0 5"});
  expect_points(j["points"], {{2, 1, 5}}, 1e-12);  // (0,−1) about (1,1) turns to (1,0)
  EXPECT_FALSE(j["steps"][0]["derivation"].empty());
  j = run_json({"trace", "transform", "--dim", "3", "--points", "1,2,3", "--op", "reflect xy",
                "--op", "shear z 1 0", "--op", "scale 2 2 2 about 1,1,1", "--op",
                "matrix 1,0,0,1,0,1,0,0,0,0,1,0,0,0,0,1"});
  // (1,2,3) → (1,2,−3) → (−2,2,−3) → (−5,3,−7) → (−4,3,−7)
  expect_points(j["points"], {{-4, 3, -7}}, 1e-12);
  j = run_json({"trace", "transform", "--points", "2,3", "--op", "reflect line 1 0", "--op",
                "shear x 2", "--op", "reflect y=-x"});
  expect_points(j["points"], {{-2, -7}}, 1e-12);  // (3,2) → (7,2) → (−2,−7)
}

TEST(TraceTransform, BadInputIsAUsageError) {
  std::string err;
  EXPECT_EQ(status_of({"trace", "transform", "--points", "1,2", "--op", "spin 3"}, &err),
            kExitUsage);
  EXPECT_NE(err.find("unknown operation"), std::string::npos);
  EXPECT_EQ(status_of({"trace", "transform", "--points", "1,2,3", "--op", "scale 2 2"}, &err),
            kExitUsage);
  EXPECT_NE(err.find("needs 2 coordinates"), std::string::npos) << err;
  EXPECT_EQ(status_of({"trace", "transform", "--dim", "4", "--points", "1,2", "--op", "scale 2 2"}),
            kExitUsage);
  EXPECT_EQ(status_of({"trace", "transform", "--points", "1,2", "--op", "scale 2"}, &err),
            kExitUsage);
  EXPECT_NE(err.find("missing SY"), std::string::npos) << err;
  EXPECT_EQ(status_of({"trace", "transform", "--points", "1,2", "--op", "matrix 1,2,3"}),
            kExitUsage);
  EXPECT_EQ(status_of({"trace", "transform", "--dim", "3", "--points", "1,2,3", "--op",
                       "rotate 10 axis 1,1,1 1,1,1"}),
            kExitUsage);
  EXPECT_EQ(
      status_of({"trace", "transform", "--points", "1,2", "--op", "matrix 1,0,0,0,1,0,0,0,0"}),
      kExitUsage);  // w = 0
}

TEST(TraceProject, PerspectiveMapsNearAndFarAndFindsVanishingPoints) {
  auto j = run_json({"trace", "project", "--proj", "perspective", "--fovy", "90", "--near", "1",
                     "--far", "10", "--points", "0,0,-1 1,1,-10"});
  expect_points(j["points"], {{0, 0, -1}, {0.1, 0.1, 1}}, 1e-12);
  EXPECT_TRUE(j["vanishing_points"]["x"].is_null());
  expect_points(nlohmann::json::array({j["vanishing_points"]["z"]}), {{0, 0}}, 1e-12);

  j = run_json({"trace", "project", "--proj", "two-point", "--theta", "30", "--points", "1,0,-2"});
  EXPECT_FALSE(j["vanishing_points"]["x"].is_null());
  EXPECT_TRUE(j["vanishing_points"]["y"].is_null());
  EXPECT_FALSE(j["vanishing_points"]["z"].is_null());
  EXPECT_NEAR(j["vanishing_points"]["x"][0].get<double>(), std::sqrt(3.0), 1e-12);

  j = run_json({"trace", "project", "--proj", "three-point", "--points", "1,1,-2"});
  for (const char* a : {"x", "y", "z"}) EXPECT_FALSE(j["vanishing_points"][a].is_null()) << a;
}

TEST(TraceProject, ParallelProjections) {
  auto j = run_json({"trace", "project", "--proj", "cavalier", "--phi", "0", "--points", "0,0,1"});
  expect_points(j["points"], {{1, 0, 0}}, 1e-12);
  j = run_json({"trace", "project", "--proj", "isometric", "--points", "1,0,0 0,1,0 0,0,1"});
  for (int i = 0; i < 3; ++i) {
    const double x = j["points"][i][0], y = j["points"][i][1];
    EXPECT_NEAR(std::hypot(x, y), std::sqrt(2.0 / 3.0), 1e-12);
  }
  j = run_json(
      {"trace", "project", "--proj", "ortho", "--box", "-2,2,-1,1,1,5", "--points", "2,1,-5"});
  expect_points(j["points"], {{1, 1, 1}}, 1e-12);
  j = run_json({"trace", "project", "--proj", "top", "--points", "1,2,3"});
  expect_points(j["points"], {{1, -3, 0}}, 1e-12);
  EXPECT_EQ(status_of({"trace", "project", "--proj", "fisheye", "--points", "1,2,3"}), kExitUsage);
  EXPECT_EQ(status_of({"trace", "project", "--proj", "frustum", "--box", "-1,1,-1,1,0,5",
                       "--points", "1,2,3"}),
            kExitUsage);
}

TEST(TraceView, LookAtAndPhigsForms) {
  auto j = run_json(
      {"trace", "view", "--eye", "0,0,5", "--at", "0,0,0", "--up", "0,1,0", "--points", "0,0,0"});
  expect_points(nlohmann::json::array({j["u"], j["v"], j["n"]}), {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                1e-15);
  expect_points(j["points"], {{0, 0, -5}}, 1e-12);
  j = run_json({"trace", "view", "--vrp", "1,2,3", "--vpn", "1,0,0", "--vup", "0,1,0"});
  expect_points(nlohmann::json::array({j["n"], j["u"]}), {{1, 0, 0}, {0, 0, -1}}, 1e-15);
  std::string err;
  EXPECT_EQ(status_of({"trace", "view", "--eye", "0,0,5", "--at", "0,0,0", "--up", "0,0,1"}, &err),
            kExitUsage);
  EXPECT_NE(err.find("parallel to the line of sight"), std::string::npos);
  EXPECT_EQ(status_of({"trace", "view", "--eye", "0,0,5"}), kExitUsage);
  EXPECT_EQ(status_of({"trace", "view", "--eye", "0,0,5", "--at", "0,0,0", "--vrp", "1,1,1"}),
            kExitUsage);
}

}  // namespace
}  // namespace facet::cli
