// `facet trace line|circle|ellipse` in JSON: the textbook Bresenham table and every pixel.
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"
#include "facet/raster/midpoint_circle.hpp"

namespace facet::cli {
namespace {

using testing::run_json;
using testing::status_of;

TEST(TraceRaster, BresenhamTableOfTheTextbookExample) {
  // (20, 10) to (30, 18): Δx = 10, Δy = 8, p_k = 6, 2, −2, 14, 10, 6, 2, −2, 14, 10.
  const auto j = run_json({"trace", "line", "--algo", "bresenham", "20", "10", "30", "18"});
  std::vector<double> p;
  for (const auto& s : j["steps"]) {
    if (s["label"] == "k") p.push_back(s["values"]["p"].get<double>());
  }
  EXPECT_EQ(p, (std::vector<double>{6, 2, -2, 14, 10, 6, 2, -2, 14, 10}));
  const std::vector<std::vector<int>> pixels = j["pixels"];
  EXPECT_EQ(pixels.front(), (std::vector<int>{20, 10}));
  EXPECT_EQ(pixels[3], (std::vector<int>{23, 12}));
  EXPECT_EQ(pixels.back(), (std::vector<int>{30, 18}));
  EXPECT_EQ(pixels.size(), 11u);
}

TEST(TraceRaster, CirclesAndEllipsesListEveryPixel) {
  auto j = run_json({"trace", "circle", "10", "--center", "3,4"});
  const auto lib = raster::circle_pixels(raster::CircleAlgorithm::kMidpoint, 3, 4, 10);
  ASSERT_EQ(j["pixels"].size(), lib.size());
  EXPECT_EQ(j["pixels"][0][0].get<int>(), lib[0].x);
  j = run_json({"trace", "circle", "--algo", "bresenham", "7"});
  EXPECT_EQ(j["algorithm"], "bresenham circle");
  j = run_json({"trace", "ellipse", "8", "6"});
  EXPECT_FALSE(j["pixels"].empty());
  j = run_json({"trace", "line", "--algo", "dda", "0", "0", "0", "0"});
  EXPECT_EQ(j["pixels"].size(), 1u);
}

TEST(TraceRaster, FillAndInside) {
  auto j = run_json({"trace", "fill", "--polygon", "1,1 4,1 4,3 1,3"});
  ASSERT_EQ(j["spans"].size(), 2u);
  EXPECT_EQ(j["spans"][0]["x_begin"], 1);
  EXPECT_EQ(j["spans"][0]["x_end"], 4);
  EXPECT_EQ(j["steps"][0]["label"], "edge");
  const std::string star = "5,10 8,1 0,7 10,7 2,1";
  j = run_json({"trace", "inside", "--polygon", star, "--point", "5,5"});
  EXPECT_EQ(j["crossings"], 2);
  EXPECT_FALSE(j["even_odd"].get<bool>());
  EXPECT_TRUE(j["nonzero"].get<bool>());
  EXPECT_EQ(status_of({"trace", "fill", "--polygon", "1,1 4,1", "--json"}), kExitUsage);
  EXPECT_EQ(status_of({"trace", "fill", "--polygon", "1,1 4,1 3,3", "--rule", "odd"}), kExitUsage);
}

TEST(TraceRaster, BadInput) {
  EXPECT_EQ(status_of({"trace", "line", "--algo", "wu", "0", "0", "1", "1"}), kExitUsage);
  EXPECT_EQ(status_of({"trace", "line", "0", "0", "1.5", "1"}), kExitUsage);
  EXPECT_EQ(status_of({"trace", "line", "0", "0", "1"}), kExitUsage);
  EXPECT_EQ(status_of({"trace", "circle", "-3"}), kExitUsage);
  EXPECT_EQ(status_of({"trace", "circle", "3", "--center", "1.5,2"}), kExitUsage);
  EXPECT_EQ(status_of({"trace", "line", "0", "0", "3000000", "1"}), kExitUsage);
}

}  // namespace
}  // namespace facet::cli
