// The five line clippers on known cases, and a property test demanding that all of them agree
// on 100,000 random segments.
#include <functional>
#include <random>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "facet/clip/cohen_sutherland.hpp"
#include "facet/clip/cyrus_beck.hpp"
#include "facet/clip/liang_barsky.hpp"
#include "facet/clip/midpoint_subdivision.hpp"
#include "facet/clip/nicholl_lee_nicholl.hpp"
#include "facet/clip/sutherland_hodgman.hpp"
#include "facet/core/error.hpp"
#include "support/matrix_near.hpp"

namespace facet::clip {
namespace {

using Clipper = std::function<ClippedSegment(glm::dvec2, glm::dvec2, const ClipWindow&)>;

struct Named {
  const char* name;
  Clipper clip;
};

const std::vector<Named>& clippers() {
  static const std::vector<Named> all = {
      {"cohen-sutherland", [](auto a, auto b, const auto& w) { return cohen_sutherland(a, b, w); }},
      {"liang-barsky", [](auto a, auto b, const auto& w) { return liang_barsky(a, b, w); }},
      {"cyrus-beck", [](auto a, auto b, const auto& w) { return cyrus_beck(a, b, w); }},
      {"nicholl-lee-nicholl",
       [](auto a, auto b, const auto& w) { return nicholl_lee_nicholl(a, b, w); }},
      {"midpoint", [](auto a, auto b, const auto& w) { return midpoint_subdivision(a, b, w); }},
  };
  return all;
}

const ClipWindow kWindow = ClipWindow::make(0, 0, 10, 10);

void expect_clip(glm::dvec2 a, glm::dvec2 b, std::optional<Segment> want) {
  for (const Named& c : clippers()) {
    const ClippedSegment got = c.clip(a, b, kWindow);
    ASSERT_EQ(got.has_value(), want.has_value()) << c.name;
    if (!want) continue;
    EXPECT_TRUE(facet::testing::vectors_near(got->p0, want->p0, 1e-9)) << c.name;
    EXPECT_TRUE(facet::testing::vectors_near(got->p1, want->p1, 1e-9)) << c.name;
  }
}

TEST(LineClippers, KnownCases) {
  expect_clip({-5, 5}, {15, 5}, Segment{{0, 5}, {10, 5}});     // through, horizontal
  expect_clip({5, 15}, {5, -5}, Segment{{5, 10}, {5, 0}});     // through, vertical, downwards
  expect_clip({2, 2}, {8, 8}, Segment{{2, 2}, {8, 8}});        // inside
  expect_clip({-5, -5}, {-1, 20}, std::nullopt);               // left of the window
  expect_clip({-5, 3}, {5, 13}, Segment{{0, 8}, {2, 10}});     // enters left, leaves top
  expect_clip({-1, 12}, {12, -1}, Segment{{1, 10}, {10, 1}});  // corner to corner region
  expect_clip({-2, 9}, {2, 13}, std::nullopt);                 // misses the corner
  expect_clip({5, 5}, {20, 5}, Segment{{5, 5}, {10, 5}});      // starts inside
  expect_clip({12, 12}, {15, 30}, std::nullopt);               // both in the same corner
  expect_clip({3, 4}, {3, 4}, Segment{{3, 4}, {3, 4}});        // zero length, inside
  expect_clip({-3, 4}, {-3, 4}, std::nullopt);                 // zero length, outside
  expect_clip({-5, 12}, {12, -5}, Segment{{0, 7}, {7, 0}});    // corner region (x + y = 7)
}

TEST(LineClippers, CohenSutherlandOutcodesUseTheTextbookBitOrder) {
  EXPECT_EQ(outcode({5, 5}, kWindow), 0);
  EXPECT_EQ(outcode({5, 11}, kWindow), 0b1000);   // above
  EXPECT_EQ(outcode({5, -1}, kWindow), 0b0100);   // below
  EXPECT_EQ(outcode({11, 5}, kWindow), 0b0010);   // right
  EXPECT_EQ(outcode({-1, 5}, kWindow), 0b0001);   // left
  EXPECT_EQ(outcode({-1, 11}, kWindow), 0b1001);  // above and left
  Trace trace;
  cohen_sutherland({-5, 3}, {5, 13}, kWindow, &trace);
  ASSERT_GE(trace.steps().size(), 3u);
  EXPECT_NE(trace.steps()[0].detail.find("code(P0) = 0001, code(P1) = 1000"), std::string::npos)
      << trace.to_text();
  EXPECT_EQ(trace.steps().back().label, "accept");
}

TEST(LineClippers, LiangBarskyTraceHasThePQTable) {
  Trace trace;
  liang_barsky({-5, 5}, {15, 5}, kWindow, &trace);
  ASSERT_EQ(trace.steps().size(), 5u);
  EXPECT_EQ(trace.steps()[0].values[0].value, -20);  // p1 = −Δx
  EXPECT_EQ(trace.steps()[0].values[1].value, -5);   // q1 = x0 − xmin
  EXPECT_EQ(trace.steps()[2].label, "k = 3 (bottom)");
  EXPECT_NE(trace.steps()[2].detail.find("p = 0"), std::string::npos);
}

TEST(LineClippers, CyrusBeckClipsAgainstAnyConvexPolygon) {
  const glm::dvec2 diamond[] = {{0, -5}, {5, 0}, {0, 5}, {-5, 0}};
  const ConvexWindow w(diamond);
  const ClippedSegment s = cyrus_beck({-10, 0}, {10, 0}, w);
  ASSERT_TRUE(s);
  EXPECT_TRUE(facet::testing::vectors_near(s->p0, {-5, 0}, 1e-12));
  EXPECT_TRUE(facet::testing::vectors_near(s->p1, {5, 0}, 1e-12));
  EXPECT_FALSE(cyrus_beck({4, 4}, {10, 4}, w));
  // Clockwise input is accepted and reoriented; repeated and collinear vertices are dropped.
  const glm::dvec2 cw[] = {{0, 0}, {0, 10}, {0, 10}, {5, 10}, {10, 10}, {10, 0}};
  EXPECT_EQ(ConvexWindow(cw).vertices().size(), 4u);
  EXPECT_GT(signed_area(ConvexWindow(cw).vertices()), 0);
}

TEST(LineClippers, BadWindowsAndSegmentsAreErrors) {
  EXPECT_THROW(ClipWindow::make(10, 0, 0, 10), Error);  // inverted
  EXPECT_THROW(ClipWindow::make(0, 0, 0, 10), Error);   // empty
  EXPECT_THROW(ClipWindow::make(0, 0, NAN, 10), Error);
  const glm::dvec2 concave[] = {{0, 0}, {10, 0}, {5, 2}, {10, 10}, {0, 10}};
  try {
    ConvexWindow w(concave);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not convex"), std::string::npos);
  }
  const glm::dvec2 pentagram[] = {{0, 10}, {6, -8}, {-9.5, 3}, {9.5, 3}, {-6, -8}};
  EXPECT_THROW(ConvexWindow{pentagram}, Error);
  const glm::dvec2 line[] = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_THROW(ConvexWindow{line}, Error);
  for (const Named& c : clippers()) {
    EXPECT_THROW(c.clip({0, 0}, {INFINITY, 1}, kWindow), Error) << c.name;
    EXPECT_THROW(c.clip({NAN, 0}, {1, 1}, kWindow), Error) << c.name;
  }
}

TEST(LineClippers, AllFiveAgreeOnRandomSegments) {
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> coord(-30, 40), corner(-5, 5), size(0.5, 15);
  int visible = 0;
  ClipWindow w = kWindow;
  for (int i = 0; i < 100000; ++i) {
    // A new window every 100 segments; segments around and across it.
    if (i % 100 == 0) {
      const double x = corner(rng), y = corner(rng);
      w = ClipWindow::make(x, y, x + size(rng), y + size(rng));
    }
    const glm::dvec2 a{coord(rng) / 2, coord(rng) / 2}, b{coord(rng) / 2, coord(rng) / 2};
    const ClippedSegment ref = liang_barsky(a, b, w);
    visible += ref.has_value();
    const double scale = 1e-9 * std::max({1.0, glm::length(a), glm::length(b)});
    for (const Named& c : clippers()) {
      const ClippedSegment got = c.clip(a, b, w);
      if (got.has_value() != ref.has_value()) {
        // Only a segment that grazes the window (a visible part shorter than the tolerance) may
        // be accepted by one and rejected by another.
        const ClippedSegment& s = got ? got : ref;
        ASSERT_LT(glm::length(s->p1 - s->p0), scale)
            << c.name << " disagrees on case " << i << ": (" << a.x << ", " << a.y << ") - (" << b.x
            << ", " << b.y << ")";
        continue;
      }
      if (!ref) continue;
      ASSERT_TRUE(facet::testing::vectors_near(got->p0, ref->p0, scale)) << c.name << " case " << i;
      ASSERT_TRUE(facet::testing::vectors_near(got->p1, ref->p1, scale)) << c.name << " case " << i;
    }
  }
  EXPECT_GT(visible, 20000);  // the set exercises both outcomes
  EXPECT_LT(visible, 80000);
}

}  // namespace
}  // namespace facet::clip
