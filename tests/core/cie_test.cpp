#include "facet/core/cie.hpp"

#include <gtest/gtest.h>

#include "facet/core/transfer.hpp"
#include "support/matrix_near.hpp"

namespace facet {
namespace {

using testing::expect_near3;

TEST(Cie, D65WhitePoint) {
  expect_near3(d65_white_xyz(), {0.9505, 1.0, 1.089}, 1e-3);
  expect_near3(linear_rgb_to_xyz({1, 1, 1}), d65_white_xyz(), 1e-12);
  const glm::dvec3 xyY = xyz_to_xyY(d65_white_xyz());
  EXPECT_NEAR(xyY.x, 0.3127, 1e-12);
  EXPECT_NEAR(xyY.y, 0.3290, 1e-12);
  EXPECT_NEAR(xyY.z, 1.0, 1e-12);
}

TEST(Cie, DerivedSrgbMatrixMatchesThePublishedOne) {
  // IEC 61966-2-1 (rounded to 4 decimals there, so the tolerance is 1e-4).
  const glm::dmat3& m = srgb_to_xyz_matrix();
  const double published[3][3] = {
      {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col)
      EXPECT_NEAR(m[col][row], published[row][col], 1e-4) << row << "," << col;
  // The Y row is the luminance of the primaries, summing to 1.
  EXPECT_NEAR(m[0][1] + m[1][1] + m[2][1], 1.0, 1e-12);
  const glm::dmat3 identity = srgb_to_xyz_matrix() * xyz_to_srgb_matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(identity[i][j], i == j ? 1.0 : 0.0, 1e-12);
}

TEST(Cie, LabKnownValues) {
  expect_near3(xyz_to_lab(d65_white_xyz()), {100, 0, 0}, 1e-9);
  expect_near3(xyz_to_lab({0, 0, 0}), {0, 0, 0}, 1e-9);
  // sRGB red (1, 0, 0): L* 53.24, a* 80.09, b* 67.20 (common reference value, 2 decimals).
  const glm::dvec3 red = xyz_to_lab(linear_rgb_to_xyz({1, 0, 0}));
  expect_near3(red, {53.24, 80.09, 67.20}, 0.02);
  // 18% grey has L* ≈ 49.5; the linear segment near black: Y = 0.001 → L* = 903.3 · Y.
  EXPECT_NEAR(xyz_to_lab(0.18 * d65_white_xyz()).x, 49.496, 1e-3);
  EXPECT_NEAR(xyz_to_lab(0.001 * d65_white_xyz()).x, 0.9033, 1e-4);
}

TEST(Cie, RoundTrips) {
  for (double x = 0.0; x <= 1.0; x += 0.1) {
    for (double y = 0.0; y <= 1.0; y += 0.1) {
      for (double z = 0.0; z <= 1.0; z += 0.1) {
        const glm::dvec3 c{x, y, z};
        expect_near3(lab_to_xyz(xyz_to_lab(c)), c, 1e-12);
        // xyY cannot hold a colour with Y = 0 but X or Z non-zero (it has no luminance to scale).
        if (y > 0) expect_near3(xyY_to_xyz(xyz_to_xyY(c)), c, 1e-12);
        expect_near3(xyz_to_linear_rgb(linear_rgb_to_xyz(c)), c, 1e-12);
      }
    }
  }
  expect_near3(xyz_to_xyY({0, 0, 0}), {kD65.x, kD65.y, 0}, 0);
  expect_near3(xyY_to_xyz({0.3, 0.0, 0.5}), {0, 0, 0}, 0);
}

TEST(Cie, SpectralLocusTableAndInterpolation) {
  EXPECT_EQ(spectral_locus(520), glm::dvec2(0.0743, 0.8338));
  EXPECT_EQ(spectral_locus(700), glm::dvec2(0.7347, 0.2653));
  EXPECT_EQ(spectral_locus(380), glm::dvec2(0.1741, 0.0050));
  EXPECT_EQ(spectral_locus(200), spectral_locus(380));  // clamped
  const glm::dvec2 mid = spectral_locus(517.5);
  EXPECT_NEAR(mid.x, (0.0389 + 0.0743) / 2, 1e-12);
  EXPECT_NEAR(mid.y, (0.8120 + 0.8338) / 2, 1e-12);
}

TEST(Cie, SpectralLocusEnclosesTheSrgbGamut) {
  for (glm::dvec2 p : {kSrgbRed, kSrgbGreen, kSrgbBlue, kD65}) {
    EXPECT_TRUE(inside_spectral_locus(p)) << p.x << ", " << p.y;
  }
  EXPECT_FALSE(inside_spectral_locus({0.05, 0.05}));
  EXPECT_FALSE(inside_spectral_locus({0.7, 0.7}));
}

}  // namespace
}  // namespace facet
