// Dash patterns and Wu's antialiased lines, alone and through the canvas.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/canvas.hpp"
#include "facet/raster/line_pattern.hpp"
#include "facet/raster/wu_line.hpp"

namespace facet::raster {
namespace {

const Rgba8 kBlack{0, 0, 0, 255}, kWhite{255, 255, 255, 255};

TEST(LinePattern, MasksAndDashes) {
  const LinePattern m = LinePattern::mask("11100110011");
  EXPECT_EQ(m.period(), 11u);
  EXPECT_TRUE(m.on(0));
  EXPECT_FALSE(m.on(3));
  EXPECT_TRUE(m.on(11));  // repeats
  const int on_off[] = {2, 1};
  const LinePattern d = LinePattern::dashes(on_off);
  EXPECT_TRUE(d.on(0) && d.on(1) && !d.on(2) && d.on(3));
  EXPECT_TRUE(LinePattern().solid());
  EXPECT_THROW(LinePattern::mask(""), Error);
  EXPECT_THROW(LinePattern::mask("1021"), Error);
  const int odd[] = {1, 2, 3};
  EXPECT_THROW(LinePattern::dashes(odd), Error);
}

TEST(LinePattern, CanvasLinesFollowTheMaskAcrossSegments) {
  ImageRgba8 image(40, 10, kBlack);
  Canvas c(image.view());
  c.set_color(kWhite);
  c.set_line_pattern(LinePattern::mask("11100110011"));
  c.move_to({0.5, 2.5});
  c.line_to({10.5, 2.5});  // pixels 0..10: the first period
  c.line_to({21.5, 2.5});  // pixels 10..21: starts at index 10, the shared pixel
  const std::string mask = "11100110011";
  for (int x = 0; x <= 21; ++x) {
    EXPECT_EQ(image(x, 2) == kWhite, mask[x % 11] == '1') << "pixel " << x;
  }
}

TEST(WuLine, ColumnsSumToOneAndIntegerLinesAreCrisp) {
  std::map<int, double> column;
  wu_line(1.3, 2.2, 17.8, 9.6, [&](int x, int, double c) { column[x] += c; });
  for (const auto& [x, sum] : column) {
    if (x > 1 && x < 17) {
      EXPECT_NEAR(sum, 1, 1e-12) << x;  // interior columns
    }
  }
  // A horizontal line through pixel centres lights one row at full intensity.
  int lit = 0;
  wu_line(0.5, 3.5, 9.5, 3.5, [&](int, int y, double c) {
    EXPECT_EQ(y, 3);
    EXPECT_NEAR(c, c >= 0.99 ? 1.0 : 0.5, 1e-12);
    ++lit;
  });
  EXPECT_EQ(lit, 10);
}

TEST(WuLine, CanvasBlendsByCoverage) {
  ImageRgba8 image(20, 20, kBlack);
  Canvas c(image.view());
  c.set_color(kWhite);
  c.set_antialias(true);
  c.line({0.5, 5.0}, {19.5, 5.0});  // exactly between rows 4 and 5: half each
  EXPECT_EQ(image(10, 4).r, 128);
  EXPECT_EQ(image(10, 5).r, 128);
  EXPECT_EQ(image(10, 6).r, 0);
  EXPECT_THROW(c.line({0, 0}, {1e30, 1}), Error);
}

}  // namespace
}  // namespace facet::raster
