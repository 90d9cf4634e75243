// The lane arithmetic: pow, exp2 and log2 against the C library, each lane of a vector equal to
// the scalar result, and the select/min/max helpers.
#include "facet/core/lanes.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace facet::simd {
namespace {

TEST(Lanes, Log2AndExp2AreAccurate) {
  for (float x = 1e-30f; x < 1e30f; x *= 1.37f) {
    EXPECT_NEAR(log2(x), std::log2(static_cast<double>(x)),
                2e-6 * std::max(1.0, std::abs(std::log2(static_cast<double>(x)))))
        << x;
  }
  for (float y = -126; y <= 127; y += 0.173f) {
    const double r = std::exp2(static_cast<double>(y));
    EXPECT_NEAR(exp2(y) / r, 1, 1e-6) << y;
  }
  EXPECT_EQ(exp2(0.0f), 1.0f);
  EXPECT_EQ(exp2(10.0f), 1024.0f);
  EXPECT_EQ(exp2(-1000.0f), exp2(-126.0f));  // clamped
}

TEST(Lanes, PowOverTheLightingRange) {
  double worst = 0;
  for (float x = 1e-6f; x <= 1.0f; x *= 1.01f) {
    for (float e : {0.5f, 1.0f, 7.0f, 32.0f, 128.0f}) {
      const double r = std::pow(static_cast<double>(x), static_cast<double>(e));
      if (r > 1e-30) worst = std::max(worst, std::abs(pow(x, e) - r) / r);
    }
  }
  EXPECT_LT(worst, 2e-5);
  EXPECT_EQ(pow(0.0f, 0.0f), 1.0f);  // GL's 0⁰
  EXPECT_EQ(pow(0.0f, 3.0f), 0.0f);
  EXPECT_EQ(pow(-0.5f, 3.0f), 0.0f);  // negative bases clamp to 0, as max(cos, 0)^α does
  EXPECT_EQ(pow(1.0f, 128.0f), 1.0f);
}

TEST(Lanes, EveryLaneEqualsTheScalarResult) {
  const F4 x{0.001f, 0.25f, 0.7f, 1.0f};
  const F4 p = pow(x, 23.5f), l = log2(x), e = exp2(x * -40.0f), s = sqrt(x);
  for (int i = 0; i < kLanes; ++i) {
    EXPECT_EQ(p[i], pow(x[i], 23.5f));
    EXPECT_EQ(l[i], log2(x[i]));
    EXPECT_EQ(e[i], exp2(x[i] * -40.0f));
    EXPECT_EQ(s[i], std::sqrt(x[i]));
  }
}

TEST(Lanes, SelectMinMaxAndVectors) {
  const F4 a{1, 5, -2, 0}, b{3, 4, -1, 0};
  const F4 hi = max(a, b), lo = min(a, b), picked = select(a > b, a, b);
  const float want_hi[4] = {3, 5, -1, 0}, want_lo[4] = {1, 4, -2, 0};
  for (int i = 0; i < kLanes; ++i) {
    EXPECT_EQ(hi[i], want_hi[i]);
    EXPECT_EQ(lo[i], want_lo[i]);
    EXPECT_EQ(picked[i], want_hi[i]);
  }
  EXPECT_EQ(clamp01(1.5f), 1.0f);
  EXPECT_EQ(clamp01(-0.5f), 0.0f);
  const Vec3<float> u{1, 2, 3}, v{4, 5, 6};
  EXPECT_EQ(dot(u, v), 32.0f);
  const Vec3<float> w = add_scaled(u - v, glm::vec3(1, 2, 3), 2.0f);
  EXPECT_EQ(w.x, -1.0f);
  EXPECT_EQ(w.y, 1.0f);
  EXPECT_EQ(w.z, 3.0f);
}

}  // namespace
}  // namespace facet::simd
