#include "facet/core/trace.hpp"

#include <gtest/gtest.h>

namespace facet {
namespace {

TEST(Trace, FormatsNumbersCompactly) {
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(120), "120");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(format_number(1e-7), "1e-07");
}

TEST(Trace, TextHasOneLinePerStep) {
  Trace t;
  t.step("max", "largest of R, G, B", {{"max", 0.6}});
  t.step("note", "no values");
  t.step("pqt", "three", {{"p", 1}, {"q", 2}, {"t", 3}});
  EXPECT_EQ(t.steps().size(), 3u);
  EXPECT_EQ(t.to_text(),
            "max: largest of R, G, B  [max = 0.6]\n"
            "note: no values\n"
            "pqt: three  [p = 1, q = 2, t = 3]\n");
}

}  // namespace
}  // namespace facet
