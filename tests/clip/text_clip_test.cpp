#include "facet/clip/text_clip.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace facet::clip {
namespace {

// "HELLO" in 8×12 cells starting at x = 96: the last two cells cross x = 120.
std::vector<CharBox> hello() {
  std::vector<CharBox> boxes;
  for (int i = 0; i < 5; ++i) boxes.push_back({96.0 + 8 * i, 10, 8, 12});
  return boxes;
}

TEST(TextClip, AllOrNoneString) {
  EXPECT_FALSE(string_fits(hello(), ClipWindow::make(0, 0, 120, 100)));
  EXPECT_TRUE(string_fits(hello(), ClipWindow::make(0, 0, 200, 100)));
}

TEST(TextClip, AllOrNoneCharacter) {
  EXPECT_EQ(characters_that_fit(hello(), ClipWindow::make(0, 0, 120, 100)),
            (std::vector<bool>{true, true, true, false, false}));
  EXPECT_EQ(characters_that_fit(hello(), ClipWindow::make(100, 0, 200, 100)),
            (std::vector<bool>{false, true, true, true, true}));
}

TEST(TextClip, PerPixel) {
  // An 8×12 glyph at (116, 10) against xmax = 120: pixel centres 116.5 … 119.5 are inside.
  const auto r = visible_pixels(116, 10, 8, 12, ClipWindow::make(0, 0, 120, 100));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->x, 0);
  EXPECT_EQ(r->width, 4);
  EXPECT_EQ(r->height, 12);
  const auto bottom = visible_pixels(0, -5, 4, 10, ClipWindow::make(0, 0, 100, 100));
  ASSERT_TRUE(bottom);
  EXPECT_EQ(bottom->y, 5);
  EXPECT_EQ(bottom->height, 5);
  EXPECT_FALSE(visible_pixels(200, 10, 8, 12, ClipWindow::make(0, 0, 120, 100)));
}

}  // namespace
}  // namespace facet::clip
