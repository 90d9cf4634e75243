// The inline rounding functions against the maths library's.
#include "facet/core/rounding.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace facet {
namespace {

TEST(FloorCeilToInt, AgreeWithFloorAndCeil) {
  for (double v : {0.0, 0.5, -0.5, 1.0, -1.0, 2.999, -2.999, 1e9, -1e9, -0.0}) {
    EXPECT_EQ(floor_to_int(v), static_cast<int>(std::floor(v))) << v;
    EXPECT_EQ(ceil_to_int(v), static_cast<int>(std::ceil(v))) << v;
  }
}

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
    const double x = u(rng) * 256;  // window coordinates in sub-pixels (8 bits)
    ASSERT_EQ(round_half_away(x), std::llround(x)) << x;
  }
}

}  // namespace
}  // namespace facet
