// Golden-image checks for GoogleTest.
//
// expect_golden(image, "name", tolerance) compares an image with tests/golden/name.png. On a
// mismatch — or when the golden is missing, which is a failure — it writes name.actual.png and
// name.diff.png under the build's test-output/ directory and says where. Goldens are rewritten
// only by running the tests with FACET_UPDATE_GOLDENS=1 (`make update-goldens`).
#pragma once

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "facet/core/any_image.hpp"

namespace facet::testing {

struct GoldenTolerance {
  int max_channel_diff = 0;               // a pixel differs when some channel is off by more
  std::int64_t max_differing_pixels = 0;  // how many may differ
};

::testing::AssertionResult matches_golden(const ByteImageView& actual, const std::string& name,
                                          const GoldenTolerance& tolerance = {});

}  // namespace facet::testing

#define FACET_EXPECT_GOLDEN(image, name, ...) \
  EXPECT_TRUE(::facet::testing::matches_golden((image), (name), ##__VA_ARGS__))
