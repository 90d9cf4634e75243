// `facet trace bezier|bspline|forward-diff|continuity` in JSON: the tables, the point, and the
// errors.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"

namespace facet::cli {
namespace {

using testing::run_json;
using testing::status_of;

TEST(TraceCurves, DeCasteljauPyramid) {
  const auto j = run_json({"trace", "bezier", "--points", "0,0 1,2 3,2 4,0", "--u", "0.5"});
  ASSERT_EQ(j["table"].size(), 4u);
  EXPECT_EQ(j["table"][1], nlohmann::json::parse("[[0.5, 1], [2, 2], [3.5, 1]]"));
  EXPECT_EQ(j["point"], nlohmann::json::parse("[2, 1.5]"));
  EXPECT_EQ(j["tangent"], nlohmann::json::parse("[4.5, 0]"));
  EXPECT_EQ(j["left"].back(), j["point"]);
  EXPECT_EQ(j["right"].front(), j["point"]);
  const auto k = run_json({"trace", "bezier", "--points", "0,0,0 0,0,3", "--u", "0.25"});
  EXPECT_EQ(k["point"], nlohmann::json::parse("[0, 0, 0.75]"));
}

TEST(TraceCurves, CoxDeBoorTableOfTheBezierKnots) {
  // {0,0,0,0,1,1,1,1}: the cubic Bernstein values at ½, 1/8 3/8 3/8 1/8.
  const auto j = run_json({"trace", "bspline", "--degree", "3", "--knots", "0,0,0,0,1,1,1,1",
                           "--points", "0,0 1,2 3,2 4,0", "--u", "0.5"});
  EXPECT_EQ(j["span"], 3);
  EXPECT_EQ(j["basis"], nlohmann::json::parse("[0.125, 0.375, 0.375, 0.125]"));
  ASSERT_EQ(j["table"].size(), 4u);
  EXPECT_EQ(j["table"][0][0]["value"], 1.0);
  EXPECT_EQ(j["point"], nlohmann::json::parse("[2, 1.5]"));
  // A rational quarter circle.
  const auto q = run_json({"trace", "bspline", "--degree", "2", "--points", "1,0 1,1 0,1",
                           "--weights", "1,0.7071067811865476,1", "--u", "0.3"});
  const double x = q["point"][0], y = q["point"][1];
  EXPECT_NEAR(std::hypot(x, y), 1, 1e-12);
}

TEST(TraceCurves, ForwardDifferencesOfTheTextsCubic) {
  const auto j =
      run_json({"trace", "forward-diff", "--coeffs", "1,3,2,1", "--h", "0.1", "--steps", "10"});
  ASSERT_EQ(j["table"].size(), 4u);
  for (const auto& d : j["table"][3]) EXPECT_NEAR(d.get<double>(), 0.006, 1e-12);
  EXPECT_NEAR(j["point"].get<double>(), 1 + 3 + 2 + 1, 1e-12);
  EXPECT_NEAR(j["horner"].get<double>(), 7, 1e-12);
  EXPECT_EQ(j["values"].size(), 11u);
}

// Two cubics joined: mirrored control points give C¹ but not C² (the second derivative flips);
// b₂ = a₁ + 4(a₃ − a₂) gives C²; a shorter second tangent leaves G¹ only; a kink leaves C⁰ only.
TEST(TraceCurves, ContinuityAtAJoin) {
  const auto c1 =
      run_json({"trace", "continuity", "--a", "0,0 1,1 2,1 3,0", "--b", "3,0 4,-1 5,-1 6,0"});
  EXPECT_EQ(c1["c1"], true);
  EXPECT_EQ(c1["c2"], false);
  EXPECT_EQ(c1["table"]["d2"], nlohmann::json::parse("[[0, -6], [0, 6]]"));
  const auto c2 =
      run_json({"trace", "continuity", "--a", "0,0 1,1 2,1 3,0", "--b", "3,0 4,-1 5,-3 6,0"});
  EXPECT_EQ(c2["c0"], true);
  EXPECT_EQ(c2["c1"], true);
  EXPECT_EQ(c2["c2"], true);
  EXPECT_EQ(c2["g1"], true);
  EXPECT_EQ(c2["point"], nlohmann::json::parse("[3, 0]"));
  EXPECT_EQ(c2["table"]["d1"], nlohmann::json::parse("[[3, -3], [3, -3]]"));
  EXPECT_EQ(c2["table"]["d2"], nlohmann::json::parse("[[0, -6], [0, -6]]"));
  const auto g1 =
      run_json({"trace", "continuity", "--a", "0,0 1,1 2,1 3,0", "--b", "3,0 3.5,-0.5 5,-1 6,0"});
  EXPECT_EQ(g1["c1"], false);
  EXPECT_EQ(g1["g1"], true);
  const auto c0 =
      run_json({"trace", "continuity", "--a", "0,0 1,1 2,1 3,0", "--b", "3,0 4,1 5,-1 6,0"});
  EXPECT_EQ(c0["c0"], true);
  EXPECT_EQ(c0["g1"], false);
  const auto gap = run_json({"trace", "continuity", "--a", "0,0,0 1,1,1", "--b", "1,1,2 2,2,2"});
  EXPECT_EQ(gap["c0"], false);
  EXPECT_EQ(gap["gap"], nlohmann::json::parse("[0, 0, 1]"));
}

TEST(TraceCurves, BadArguments) {
  std::string err;
  EXPECT_EQ(status_of({"trace", "bezier", "--points", "0,0 1,2", "--u", "2"}, &err), 2);
  EXPECT_NE(err.find("--u"), std::string::npos) << err;
  EXPECT_EQ(status_of({"trace", "bezier", "--points", "0,0 1"}), 2);
  EXPECT_EQ(status_of({"trace", "bspline", "--degree", "3", "--knots", "0,1,2", "--points",
                       "0,0 1,1 2,0 3,1", "--u", "0.5"},
                      &err),
            2);
  EXPECT_NE(err.find("knots"), std::string::npos) << err;
  EXPECT_EQ(status_of({"trace", "bspline", "--degree", "5", "--points", "0,0 1,1", "--u", "0"}), 2);
  EXPECT_EQ(status_of({"trace", "forward-diff", "--coeffs", "1,x"}), 2);
  EXPECT_EQ(status_of({"trace", "forward-diff", "--coeffs", "1,2", "--steps", "-1"}), 2);
  EXPECT_EQ(status_of({"trace", "continuity", "--a", "0,0 1,1", "--b", "1,1,1 2,2,2"}, &err), 2);
  EXPECT_NE(err.find("--b"), std::string::npos) << err;
}

}  // namespace
}  // namespace facet::cli
