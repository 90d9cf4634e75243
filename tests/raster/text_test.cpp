#include "facet/raster/text.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/raster/bitmap_font.hpp"

namespace facet::raster {
namespace {

const Font& font() {
  return BitmapFont::builtin();
}

Bounds bounds(std::string_view s, glm::dvec2 origin, const TextStyle& style) {
  return layout_text(font(), s, origin, style).bounds();
}

void expect_bounds(const Bounds& b, glm::dvec2 min, glm::dvec2 max) {
  EXPECT_NEAR(b.min.x, min.x, 1e-9);
  EXPECT_NEAR(b.min.y, min.y, 1e-9);
  EXPECT_NEAR(b.max.x, max.x, 1e-9);
  EXPECT_NEAR(b.max.y, max.y, 1e-9);
}

// At height 14 a font unit is 2 pixels: "HH" spans two 12-pixel advances, the last glyph's
// five columns ending at 12 + 10.
TEST(Text, PathRightFromTheBaselineAtLeft) {
  expect_bounds(bounds("HH", {100, 50}, {.height = 14}), {100, 50}, {122, 64});
}

TEST(Text, ExpansionWidensAndSpacingSeparates) {
  expect_bounds(bounds("HH", {0, 0}, {.height = 14, .expansion = 2}), {0, 0}, {44, 14});
  // Spacing 0.5 adds half the height (7 pixels) between the character bodies.
  expect_bounds(bounds("HH", {0, 0}, {.height = 14, .spacing = 0.5}), {0, 0}, {29, 14});
}

// Right to left: the first character is the rightmost, and the origin is at the right.
TEST(Text, PathLeftEndsAtTheOrigin) {
  const TextStyle style{.height = 7, .path = TextPath::kLeft};
  const Path p = layout_text(font(), "IL", {0, 0}, style);
  const Bounds b = p.bounds();
  EXPECT_EQ(b.max.x, -2);   // "I" lights columns 1 to 3 of its six
  EXPECT_EQ(b.min.x, -12);  // 'L' starts at the far left
}

TEST(Text, PathsUpAndDownStackCharacterBodies) {
  // A body is ascent + descent = 9 units; down starts with the first character's top at the
  // origin (normal alignment: centre, top).
  const Bounds down = bounds("HH", {0, 0}, {.height = 7, .path = TextPath::kDown});
  expect_bounds(down, {-2.5 - 0.5, -7 - 9}, {2.5 - 0.5, 0});
  const Bounds up = bounds("HH", {0, 0}, {.height = 7, .path = TextPath::kUp});
  expect_bounds(up, {-3, 0}, {2, 16});
}

TEST(Text, AlignmentMovesTheExtentOntoTheOrigin) {
  const TextStyle centred{
      .height = 7, .horizontal = HorizontalAlign::kCentre, .vertical = VerticalAlign::kHalf};
  // Extent of "HH": x in [0, 12), cap line 7, base 0: its centre (6, 3.5) lands on the origin.
  expect_bounds(bounds("HH", {0, 0}, centred), {-6, -3.5}, {5, 3.5});
  const TextStyle top_right{
      .height = 7, .horizontal = HorizontalAlign::kRight, .vertical = VerticalAlign::kTop};
  expect_bounds(bounds("HH", {0, 0}, top_right), {-12, -7}, {-1, 0});
  const TextStyle bottom{.height = 7, .vertical = VerticalAlign::kBottom};
  expect_bounds(bounds("HH", {0, 0}, bottom), {0, 2}, {11, 9});
}

TEST(Text, UpVectorTurnsTheText) {
  // Up = −x: the baseline runs along +y (the up vector turned clockwise).
  const Bounds b = bounds("HH", {0, 0}, {.height = 7, .up = {-1, 0}});
  expect_bounds(b, {-7, 0}, {0, 11});
  // The up vector's length does not matter.
  const Bounds c = bounds("HH", {0, 0}, {.height = 7, .up = {-5, 0}});
  expect_bounds(c, {-7, 0}, {0, 11});
}

TEST(Text, RejectsBadAttributes) {
  EXPECT_THROW(layout_text(font(), "a", {0, 0}, {.height = 0}), Error);
  EXPECT_THROW(layout_text(font(), "a", {0, 0}, {.expansion = -1}), Error);
  EXPECT_THROW(layout_text(font(), "a", {0, 0}, {.up = {0, 0}}), Error);
  EXPECT_THROW(layout_text(font(), "a", {NAN, 0}, {}), Error);
  EXPECT_TRUE(layout_text(font(), "", {0, 0}, {}).empty());
}

TEST(Text, DecodesUtf8AndReplacesInvalidBytes) {
  EXPECT_EQ(decode_utf8("a\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80"), U"aé€😀");
  EXPECT_EQ(decode_utf8("\xFF"
                        "b"),
            U"\uFFFDb");
  EXPECT_EQ(decode_utf8("\xC0\xAF"), U"\uFFFD\uFFFD");        // overlong '/'
  EXPECT_EQ(decode_utf8("\xE2\x82"), U"\uFFFD\uFFFD");        // truncated
  EXPECT_EQ(decode_utf8("\xED\xA0\x80").front(), U'\uFFFD');  // a surrogate
}

}  // namespace
}  // namespace facet::raster
