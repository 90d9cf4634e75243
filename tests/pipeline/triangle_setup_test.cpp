// Triangle setup's arithmetic: the floor division of the pixel box.
#include "facet/pipeline/triangle_setup.hpp"

#include <gtest/gtest.h>

namespace facet::pipeline {
namespace {

TEST(FloorDiv, RoundsTowardNegativeInfinity) {
  EXPECT_EQ(floor_div(7, 256), 0);
  EXPECT_EQ(floor_div(-1, 256), -1);
  EXPECT_EQ(floor_div(-256, 256), -1);
  EXPECT_EQ(floor_div(-257, 256), -2);
  EXPECT_EQ(floor_div(512, 256), 2);
}

}  // namespace
}  // namespace facet::pipeline
