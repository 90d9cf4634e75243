#include "facet/core/transfer.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

TEST(Transfer, SrgbKnownValues) {
  EXPECT_DOUBLE_EQ(srgb_encode(0), 0);
  EXPECT_NEAR(srgb_encode(1), 1, 1e-15);
  EXPECT_NEAR(srgb_decode(0.5), 0.214041, 1e-6);
  EXPECT_NEAR(srgb_encode(0.18), 0.461356, 1e-6);
  // The linear segment: 12.92 · v.
  EXPECT_DOUBLE_EQ(srgb_encode(0.001), 0.01292);
  // The two pieces meet (continuity to the precision of the standard's constants).
  EXPECT_NEAR(srgb_encode(0.0031308), srgb_encode(0.0031308 + 1e-12), 1e-7);
  EXPECT_NEAR(srgb_decode(0.04045), srgb_decode(0.04045 + 1e-12), 1e-7);
  // Negative values mirror.
  EXPECT_DOUBLE_EQ(srgb_encode(-0.25), -srgb_encode(0.25));
}

TEST(Transfer, RoundTrips) {
  for (int i = -100; i <= 1000; ++i) {
    const double v = i / 1000.0;
    EXPECT_NEAR(srgb_decode(srgb_encode(v)), v, 1e-14);
    EXPECT_NEAR(gamma_decode(gamma_encode(v, 2.2), 2.2), v, 1e-14);
  }
}

TEST(Transfer, EightBitTableAndEncoder) {
  const auto& table = srgb_decode_table();
  EXPECT_EQ(table[0], 0.0f);
  EXPECT_EQ(table[255], 1.0f);
  for (int i = 0; i < 256; ++i) {
    EXPECT_FLOAT_EQ(table[i], static_cast<float>(srgb_decode(i / 255.0)));
    EXPECT_EQ(srgb_encode_8(table[i]), i) << "code " << i;
  }
  EXPECT_EQ(srgb_encode_8(-1.0f), 0);
  EXPECT_EQ(srgb_encode_8(7.0f), 255);
}

TEST(Transfer, Gamma) {
  EXPECT_NEAR(gamma_encode(0.25, 2.0), 0.5, 1e-15);
  EXPECT_NEAR(gamma_decode(0.5, 2.0), 0.25, 1e-15);
  EXPECT_THROW(gamma_encode(0.5, 0.0), Error);
  EXPECT_THROW(gamma_decode(0.5, -1.0), Error);
}

}  // namespace
}  // namespace facet
