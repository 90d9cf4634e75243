// The precision of the elementary functions (src/glsl/elementary.hpp) against the C library's in
// double precision, over dense sweeps of their domains: each error bound stated here is the one
// docs/glsl.md gives, and each is inside GLSL's (GLSL 4.60 §4.7.1). The special values
// (infinities, NaN, zeros, the domains' ends) are checked one by one.
#include "../../src/glsl/elementary.hpp"

#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

namespace facet::glsl::elementary {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The distance from x to the exact value, in units in the last place of a float there.
double ulps(float x, double exact) {
  if (exact == 0) return x == 0 ? 0 : std::numeric_limits<double>::infinity();
  int e = 0;
  std::frexp(exact, &e);
  const double ulp = std::ldexp(1.0, std::max(e - 24, -149));
  return std::abs(static_cast<double>(x) - exact) / ulp;
}

struct Errors {
  double ulps = 0, absolute = 0;
};

// The largest errors of f against `exact` over n points from a to b.
Errors sweep(const std::function<float(float)>& f, double (*exact)(double), double a, double b,
             int n = 200001) {
  Errors worst;
  for (int k = 0; k < n; ++k) {
    const float x = static_cast<float>(a + (b - a) * k / (n - 1));
    const float y = f(x);
    const double want = exact(x);
    worst.ulps = std::max(worst.ulps, ulps(y, want));
    worst.absolute = std::max(worst.absolute, std::abs(static_cast<double>(y) - want));
  }
  return worst;
}

double exp2_exact(double x) {
  return std::exp2(x);
}
double log2_exact(double x) {
  return std::log2(x);
}

TEST(GlslElementary, Exp2IsWithinTwoUlps) {
  EXPECT_LE(sweep(exp2<float>, exp2_exact, -125, 127).ulps, 2.0);
  EXPECT_LE(sweep(exp2<float>, exp2_exact, -1, 1).ulps, 2.0);
  EXPECT_EQ(exp2(0.0f), 1.0f);
  EXPECT_EQ(exp2(10.0f), 1024.0f);
  EXPECT_EQ(exp2(-149.0f), std::ldexp(1.0f, -149));  // the smallest denormal
  EXPECT_EQ(exp2(128.0f), kInf);
  EXPECT_EQ(exp2(kInf), kInf);
  EXPECT_EQ(exp2(-kInf), 0.0f);
  EXPECT_TRUE(std::isnan(exp2(std::nanf(""))));
}

TEST(GlslElementary, ExpIsWithinGlslsBound) {
  // GLSL: 3 + 2·|x| ulp; exp2(x · log2 e) keeps well inside it.
  for (const double x0 : {-80.0, -10.0, -1.0, 0.0, 1.0, 10.0, 80.0}) {
    const Errors e = sweep(
        exp<float>, [](double x) { return std::exp(x); }, x0, x0 + 1.0, 20001);
    EXPECT_LE(e.ulps, 3.0 + 2.0 * (std::abs(x0) + 1.0)) << x0;
  }
  EXPECT_LE(sweep(
                exp<float>, [](double x) { return std::exp(x); }, -1, 1)
                .ulps,
            3.0);
}

TEST(GlslElementary, Log2IsWithinTwoUlpsAndTightNearOne) {
  EXPECT_LE(sweep(log2<float>, log2_exact, 2, 1e6).ulps, 2.0);
  EXPECT_LE(sweep(log2<float>, log2_exact, 1e-30, 0.5).ulps, 2.0);
  EXPECT_LE(sweep(log2<float>, log2_exact, 0.5, 2).absolute, std::ldexp(1.0, -23));
  EXPECT_LE(sweep(log2<float>, log2_exact, 1e-44, 1e-38).ulps, 2.0);  // denormals
  EXPECT_EQ(log2(1.0f), 0.0f);
  EXPECT_EQ(log2(8.0f), 3.0f);
  EXPECT_EQ(log2(0.0f), -kInf);
  EXPECT_EQ(log2(kInf), kInf);
  EXPECT_TRUE(std::isnan(log2(-1.0f)));
  EXPECT_LE(sweep(
                log<float>, [](double x) { return std::log(x); }, 2, 1e6)
                .ulps,
            3.0);
}

TEST(GlslElementary, PowIsExp2OfYLog2X) {
  // As GLSL defines it: exp2's bound at y · log2 x, 3 + 2·|y · log2 x| ulp, and log2's error
  // (2 ulp) carried by y, which this states as 3·|y| ulp more.
  for (const float y : {0.5f, 2.0f, 5.0f, 32.0f, -3.0f}) {
    double worst = 0;
    for (int k = 1; k <= 20000; ++k) {
      const float x = static_cast<float>(k) / 20000.0f * 4.0f;
      const double exact = std::pow(static_cast<double>(x), static_cast<double>(y));
      const double allowed = 3.0 + 2.0 * std::abs(y * std::log2(x)) + 3.0 * std::abs(y);
      worst = std::max(worst, ulps(pow(x, y), exact) / allowed);
    }
    EXPECT_LE(worst, 1.0) << y;
  }
  EXPECT_EQ(pow(2.0f, 10.0f), 1024.0f);
  EXPECT_EQ(pow(0.0f, 2.0f), 0.0f);
  EXPECT_EQ(pow(7.0f, 0.0f), 1.0f);
}

TEST(GlslElementary, SinAndCosAreWithinTwoToTheMinus22) {
  const auto sin_exact = [](double x) { return std::sin(x); };
  const auto cos_exact = [](double x) { return std::cos(x); };
  // GLSL asks 2^-11 on [−π, π]; these are far inside it, and stay so far out.
  EXPECT_LE(sweep(sin<float>, sin_exact, -3.1416, 3.1416).absolute, std::ldexp(1.0, -22));
  EXPECT_LE(sweep(cos<float>, cos_exact, -3.1416, 3.1416).absolute, std::ldexp(1.0, -22));
  EXPECT_LE(sweep(sin<float>, sin_exact, -1000, 1000).absolute, std::ldexp(1.0, -20));
  EXPECT_LE(sweep(cos<float>, cos_exact, -1000, 1000).absolute, std::ldexp(1.0, -20));
  EXPECT_LE(sweep(sin<float>, sin_exact, -1, 1).ulps, 2.0);  // relative, near 0 too
  EXPECT_EQ(sin(0.0f), 0.0f);
  EXPECT_EQ(cos(0.0f), 1.0f);
  EXPECT_TRUE(std::isnan(sin(kInf)));
  EXPECT_TRUE(std::isnan(cos(std::nanf(""))));
  // Beyond 2^16 quarter turns accuracy goes, but the values stay sines.
  for (const float x : {1e6f, 1e10f, 3e38f}) EXPECT_LE(std::abs(sin(x)), 1.0f);
}

TEST(GlslElementary, TanAndTheInverseFunctionsAreWithinFourUlps) {
  const auto within = [](const std::function<float(float)>& f, double (*exact)(double), double a,
                         double b) { return sweep(f, exact, a, b).ulps; };
  EXPECT_LE(within(
                tan<float>, [](double x) { return std::tan(x); }, -1.5, 1.5),
            4.0);
  EXPECT_LE(within(
                atan<float>, [](double x) { return std::atan(x); }, -100, 100),
            4.0);
  EXPECT_LE(within(
                asin<float>, [](double x) { return std::asin(x); }, -1, 1),
            4.0);
  EXPECT_LE(within(
                acos<float>, [](double x) { return std::acos(x); }, -1, 1),
            4.0);
  double worst = 0;
  for (int i = -100; i <= 100; ++i)
    for (int j = -100; j <= 100; ++j) {
      if (i == 0 && j == 0) continue;
      const float y = static_cast<float>(i) * 0.37f, x = static_cast<float>(j) * 0.21f;
      worst = std::max(
          worst, ulps(atan2(y, x), std::atan2(static_cast<double>(y), static_cast<double>(x))));
    }
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(atan2(1.0f, 0.0f), kHalfPi);
  EXPECT_EQ(atan2(-1.0f, -0.0f), -kHalfPi);
  EXPECT_EQ(atan(kInf), kHalfPi);
  EXPECT_TRUE(std::isnan(asin(1.5f)));
}

TEST(GlslElementary, HyperbolicFunctionsFollowTheirDefinitions) {
  // Their definitions' errors: small relative to the larger of the value and 1.
  const auto close = [](float got, double want) {
    return std::abs(static_cast<double>(got) - want) <= 1e-6 * std::max(1.0, std::abs(want));
  };
  for (int k = -400; k <= 400; ++k) {
    const float x = static_cast<float>(k) * 0.02f;
    EXPECT_TRUE(close(sinh(x), std::sinh(static_cast<double>(x)))) << x;
    EXPECT_TRUE(close(cosh(x), std::cosh(static_cast<double>(x)))) << x;
    EXPECT_TRUE(close(tanh(x), std::tanh(static_cast<double>(x)))) << x;
    EXPECT_TRUE(close(asinh(x), std::asinh(static_cast<double>(x)))) << x;
    if (x >= 1) {
      EXPECT_TRUE(close(acosh(x), std::acosh(static_cast<double>(x)))) << x;
    }
    if (std::abs(x) < 0.99f) {
      EXPECT_TRUE(close(atanh(x), std::atanh(static_cast<double>(x)))) << x;
    }
  }
  EXPECT_EQ(tanh(50.0f), 1.0f);
  EXPECT_EQ(tanh(-kInf), -1.0f);
}

}  // namespace
}  // namespace facet::glsl::elementary
