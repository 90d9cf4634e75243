#include "facet/raster/fill_pattern.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/canvas.hpp"

namespace facet::raster {
namespace {

const Rgba8 kPatternInk{0, 0, 0, 255}, kPatternPaper{255, 255, 255, 255};

TEST(FillPattern, MaskRowsRunTopToBottom) {
  const FillPattern p = FillPattern::from_mask("100/000", kPatternInk, kPatternPaper);
  ASSERT_EQ(p.tile().width(), 3);
  ASSERT_EQ(p.tile().height(), 2);
  EXPECT_EQ(p.tile()(0, 1), kPatternInk);  // top-left
  EXPECT_EQ(p.tile()(0, 0), kPatternPaper);
  // Tiled over the plane, negative coordinates included.
  EXPECT_EQ(p.at(3, 1, 0, 0), kPatternInk);
  EXPECT_EQ(p.at(-3, -1, 0, 0), kPatternInk);
  EXPECT_EQ(p.at(4, 1, 0, 0), kPatternPaper);
}

TEST(FillPattern, NamedPatterns) {
  const FillPattern checker = FillPattern::named("checker", 4, kPatternInk, kPatternPaper);
  EXPECT_EQ(checker.tile()(0, 0), kPatternPaper);
  EXPECT_EQ(checker.tile()(2, 0), kPatternInk);
  EXPECT_EQ(checker.tile()(0, 2), kPatternInk);
  const FillPattern hatch = FillPattern::named("hatch", 5, kPatternInk, kPatternPaper);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(hatch.tile()(i, i), kPatternInk);
  EXPECT_THROW(FillPattern::named("plaid", 4, kPatternInk, kPatternPaper), Error);
  EXPECT_THROW(FillPattern::named("checker", 1, kPatternInk, kPatternPaper), Error);
}

TEST(FillPattern, RejectsBadMasks) {
  EXPECT_THROW(FillPattern::from_mask("", kPatternInk, kPatternPaper), Error);
  EXPECT_THROW(FillPattern::from_mask("10/1", kPatternInk, kPatternPaper), Error);
  EXPECT_THROW(FillPattern::from_mask("12", kPatternInk, kPatternPaper), Error);
}

// Anchored to the canvas, two shapes continue one pattern; anchored to the shape, the pattern
// moves with it.
TEST(FillPattern, CanvasAndShapeAnchors) {
  auto draw = [](PatternAnchor anchor, glm::dvec2 offset) {
    ImageRgba8 image(16, 16, Rgba8{128, 128, 128, 255});
    Canvas canvas(image.view());
    canvas.set_fill_pattern(FillPattern::from_mask("10/01", kPatternInk, kPatternPaper, anchor));
    canvas.rect(offset, offset + glm::dvec2(4, 4));
    return image;
  };
  const ImageRgba8 canvas_a = draw(PatternAnchor::kCanvas, {2, 2});
  const ImageRgba8 canvas_b = draw(PatternAnchor::kCanvas, {3, 2});
  EXPECT_EQ(canvas_a(3, 3), canvas_b(3, 3));  // same canvas position, same colour
  const ImageRgba8 shape_a = draw(PatternAnchor::kShape, {2, 2});
  const ImageRgba8 shape_b = draw(PatternAnchor::kShape, {3, 2});
  EXPECT_EQ(shape_a(2, 2), shape_b(3, 2));  // same place within the shape
  EXPECT_NE(shape_a(3, 3), shape_b(3, 3));
}

}  // namespace
}  // namespace facet::raster
