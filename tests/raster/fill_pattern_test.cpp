#include "facet/raster/fill_pattern.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/canvas.hpp"

namespace facet::raster {
namespace {

const Rgba8 kInk{0, 0, 0, 255}, kPaper{255, 255, 255, 255};

TEST(FillPattern, MaskRowsRunTopToBottom) {
  const FillPattern p = FillPattern::from_mask("100/000", kInk, kPaper);
  ASSERT_EQ(p.tile().width(), 3);
  ASSERT_EQ(p.tile().height(), 2);
  EXPECT_EQ(p.tile()(0, 1), kInk);  // top-left
  EXPECT_EQ(p.tile()(0, 0), kPaper);
  // Tiled over the plane, negative coordinates included.
  EXPECT_EQ(p.at(3, 1, 0, 0), kInk);
  EXPECT_EQ(p.at(-3, -1, 0, 0), kInk);
  EXPECT_EQ(p.at(4, 1, 0, 0), kPaper);
}

TEST(FillPattern, NamedPatterns) {
  const FillPattern checker = FillPattern::named("checker", 4, kInk, kPaper);
  EXPECT_EQ(checker.tile()(0, 0), kPaper);
  EXPECT_EQ(checker.tile()(2, 0), kInk);
  EXPECT_EQ(checker.tile()(0, 2), kInk);
  const FillPattern hatch = FillPattern::named("hatch", 5, kInk, kPaper);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(hatch.tile()(i, i), kInk);
  EXPECT_THROW(FillPattern::named("plaid", 4, kInk, kPaper), Error);
  EXPECT_THROW(FillPattern::named("checker", 1, kInk, kPaper), Error);
}

TEST(FillPattern, RejectsBadMasks) {
  EXPECT_THROW(FillPattern::from_mask("", kInk, kPaper), Error);
  EXPECT_THROW(FillPattern::from_mask("10/1", kInk, kPaper), Error);
  EXPECT_THROW(FillPattern::from_mask("12", kInk, kPaper), Error);
}

// Anchored to the canvas, two shapes continue one pattern; anchored to the shape, the pattern
// moves with it.
TEST(FillPattern, CanvasAndShapeAnchors) {
  auto draw = [](PatternAnchor anchor, glm::dvec2 offset) {
    ImageRgba8 image(16, 16, Rgba8{128, 128, 128, 255});
    Canvas canvas(image.view());
    canvas.set_fill_pattern(FillPattern::from_mask("10/01", kInk, kPaper, anchor));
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
