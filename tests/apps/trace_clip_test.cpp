// `facet trace clip-line` and `clip-polygon` through the CLI, in JSON.
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"

namespace facet::cli {
namespace {

using testing::run_json;
using testing::status_of;

TEST(TraceClip, EveryLineAlgorithmGivesTheSameSegment) {
  for (const char* algo : {"cohen-sutherland", "liang-barsky", "cyrus-beck", "nln", "midpoint"}) {
    const auto j = run_json(
        {"trace", "clip-line", "--algo", algo, "--window", "0,0,10,10", "--", "-5,3", "5,13"});
    ASSERT_TRUE(j["accepted"].get<bool>()) << algo;
    EXPECT_NEAR(j["segment"][0][0].get<double>(), 0, 1e-9) << algo;
    EXPECT_NEAR(j["segment"][0][1].get<double>(), 8, 1e-9) << algo;
    EXPECT_NEAR(j["segment"][1][0].get<double>(), 2, 1e-9) << algo;
    EXPECT_NEAR(j["segment"][1][1].get<double>(), 10, 1e-9) << algo;
    EXPECT_FALSE(j["steps"].empty()) << algo;
  }
  const auto rejected = run_json({"trace", "clip-line", "--algo", "liang-barsky", "--window",
                                  "0,0,10,10", "--", "-5,-5", "-1,20"});
  EXPECT_FALSE(rejected["accepted"].get<bool>());
  EXPECT_TRUE(rejected["segment"].is_null());
  const auto polygon = run_json({"trace", "clip-line", "--algo", "cyrus-beck", "--window-polygon",
                                 "0,-5 5,0 0,5 -5,0", "--", "-10,0", "10,0"});
  EXPECT_NEAR(polygon["segment"][0][0].get<double>(), -5, 1e-12);
}

TEST(TraceClip, PolygonsBothAlgorithms) {
  auto j = run_json({"trace", "clip-polygon", "--algo", "weiler-atherton", "--polygon",
                     "0,0 9,0 9,9 6,9 6,3 3,3 3,9 0,9", "--window", "-1,5,10,8"});
  EXPECT_EQ(j["polygons"].size(), 2u);
  j = run_json({"trace", "clip-polygon", "--algo", "sutherland-hodgman", "--polygon",
                "-5,0 5,0 0,20", "--window", "-10,0,10,10"});
  ASSERT_EQ(j["polygons"].size(), 1u);
  EXPECT_EQ(j["polygons"][0].size(), 4u);
  EXPECT_EQ(j["steps"].size(), 4u);  // one stage per clip edge
}

TEST(TraceClip, BadInputIsAUsageError) {
  EXPECT_EQ(
      status_of({"trace", "clip-line", "--algo", "bogus", "--window", "0,0,1,1", "0,0", "1,1"}),
      kExitUsage);
  EXPECT_EQ(status_of({"trace", "clip-line", "--algo", "nln", "--window", "1,1,0,0", "0,0", "1,1"}),
            kExitUsage);  // inverted window
  EXPECT_EQ(status_of({"trace", "clip-line", "--algo", "nln", "--window-polygon", "0,0 1,0 0,1",
                       "0,0", "1,1"}),
            kExitUsage);  // polygon windows are for cyrus-beck
  EXPECT_EQ(status_of({"trace", "clip-polygon", "--algo", "sutherland-hodgman", "--polygon",
                       "0,0 4,0 4,4", "--clip-polygon", "0,0 10,0 5,2 10,10 0,10"}),
            kExitUsage);  // concave clip polygon
  EXPECT_EQ(status_of({"trace", "clip-polygon", "--algo", "weiler-atherton", "--polygon", "0,0 4,0",
                       "--window", "0,0,1,1"}),
            kExitUsage);
}

}  // namespace
}  // namespace facet::cli
