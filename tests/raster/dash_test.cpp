#include "facet/raster/dash.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::raster {
namespace {

double length(const std::vector<glm::dvec2>& piece) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < piece.size(); ++i) l += glm::distance(piece[i], piece[i + 1]);
  return l;
}

TEST(Dash, CutsALineIntoOnRuns) {
  const std::vector<glm::dvec2> line = {{0, 0}, {100, 0}};
  const double pattern[] = {10, 5};
  const auto pieces = dash(line, false, pattern);
  ASSERT_EQ(pieces.size(), 7u);  // on at 0, 15, 30, 45, 60, 75, 90
  for (const auto& p : pieces) EXPECT_NEAR(length(p), 10, 1e-9);
  EXPECT_NEAR(pieces[1].front().x, 15, 1e-9);
  EXPECT_NEAR(pieces[6].back().x, 100, 1e-9);
}

TEST(Dash, OffsetShiftsThePattern) {
  const std::vector<glm::dvec2> line = {{0, 0}, {30, 0}};
  const double pattern[] = {10, 5};
  const auto pieces = dash(line, false, pattern, 12);  // starts 2 into the gap
  ASSERT_FALSE(pieces.empty());
  EXPECT_NEAR(pieces.front().front().x, 3, 1e-9);
}

TEST(Dash, RunsOnAcrossCornersAndKeepsThem) {
  const std::vector<glm::dvec2> ell = {{0, 0}, {10, 0}, {10, 10}};
  const double pattern[] = {14, 2};
  const auto pieces = dash(ell, false, pattern);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].size(), 3u);  // through the corner
  EXPECT_NEAR(length(pieces[0]), 14, 1e-9);
  EXPECT_NEAR(length(pieces[1]), 4, 1e-9);
}

TEST(Dash, ClosedLinesJoinTheirFirstAndLastDash) {
  const std::vector<glm::dvec2> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  // Period 10 along a perimeter of 40: four dashes, the last run off, so nothing joins.
  const double pattern[] = {6, 4};
  EXPECT_EQ(dash(square, true, pattern).size(), 4u);
  // Period 7: dashes start at 0, 7, …, 35, and the one at 35 runs on into the first.
  const double across[] = {5, 2};
  const auto pieces = dash(square, true, across);
  EXPECT_EQ(pieces.size(), 5u);
  EXPECT_NEAR(length(pieces.back()), 10, 1e-9);
}

TEST(Dash, RejectsBadPatterns) {
  const std::vector<glm::dvec2> line = {{0, 0}, {1, 0}};
  const double odd[] = {1, 2, 3};
  const double zero[] = {0, 0};
  const double negative[] = {1, -1};
  EXPECT_THROW(dash(line, false, odd), Error);
  EXPECT_THROW(dash(line, false, zero), Error);
  EXPECT_THROW(dash(line, false, negative), Error);
}

}  // namespace
}  // namespace facet::raster
