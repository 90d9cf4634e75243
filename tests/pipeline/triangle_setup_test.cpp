// Triangle setup's arithmetic: the inline rounding of window coordinates to sub-pixels against
// std::llround, and the floor division of the pixel box.
#include "facet/pipeline/triangle_setup.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace facet::pipeline {
namespace {

TEST(RoundHalfAway, AgreesWithLlroundOnHalvesAndNeighbours) {
  for (double whole = -5000; whole <= 5000; whole += 1) {
    for (double f : {0.0, 0.5, -0.5, 0.25, -0.25, 0.75, -0.75}) {
      const double v = whole + f;
      for (double x : {v, std::nextafter(v, -1e9), std::nextafter(v, 1e9)})
        ASSERT_EQ(round_half_away(x), std::llround(x)) << x;
    }
  }
  for (double x : {0.49999999999999994, -0.49999999999999994, 4503599627370495.5,
                   -4503599627370495.5, 9007199254740993.0, 1e18, -1e18})
    EXPECT_EQ(round_half_away(x), std::llround(x)) << x;
}

TEST(RoundHalfAway, AgreesWithLlroundOnSubpixelCoordinates) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10200, 10200);
  for (int i = 0; i < 1000000; ++i) {
    const double x = u(rng) * kSubpixel;
    ASSERT_EQ(round_half_away(x), std::llround(x)) << x;
  }
}

TEST(FloorDiv, RoundsTowardNegativeInfinity) {
  EXPECT_EQ(floor_div(7, 256), 0);
  EXPECT_EQ(floor_div(-1, 256), -1);
  EXPECT_EQ(floor_div(-256, 256), -1);
  EXPECT_EQ(floor_div(-257, 256), -2);
  EXPECT_EQ(floor_div(512, 256), 2);
}

}  // namespace
}  // namespace facet::pipeline
