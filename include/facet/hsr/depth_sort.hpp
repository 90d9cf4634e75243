// Depth sort (Newell, Newell and Sancha): the painter's algorithm made correct. The polygons are
// sorted by their farthest depth; the farthest, P, is painted unless it might obscure a polygon Q
// whose depth extent overlaps its own. For each such Q the tests, cheapest first — any one that
// succeeds clears the pair:
//
//   1. the x extents do not overlap;   2. the y extents do not overlap;
//   3. P lies wholly on the far side of Q's plane;   4. Q lies wholly on the near side of P's
//   plane;
//   5. the projections of P and Q do not overlap.
//
// When all fail, Q is moved ahead of P if it can be painted first (Q wholly behind P's plane, or
// P wholly in front of Q's plane), and marked; a marked polygon that must move again shows a
// cycle (or the two pass through one another), and one of them is split by the other's plane,
// the pieces going back into the list. In window space the viewer looks along +z, so "near" is
// the side of smaller z. A grid over the window finds the polygons near P, so pairs whose
// rectangles share no cell (which tests 1 and 2 would clear) are not compared at all.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

enum class DepthSortTest {
  kDepthExtents,  // no overlap in z: nothing to test
  kXExtents,
  kYExtents,
  kPBehindQPlane,   // test 3
  kQFrontOfPPlane,  // test 4
  kProjections,     // test 5
  kNone,            // all failed
};
std::string_view to_string(DepthSortTest test);

struct DepthSortEvent {
  enum class Kind { kCleared, kMoved, kSplit, kPainted } kind = Kind::kPainted;
  std::uint32_t p = 0, q = 0;                 // polygon ids (see DepthSortResult::polygons)
  DepthSortTest test = DepthSortTest::kNone;  // for kCleared: the test that cleared P against Q
  std::uint32_t split = 0;                    // for kSplit: the polygon that was cut (p or q)
};

struct DepthSortResult {
  std::vector<ScreenPolygon> polygons;  // the input, then every piece made, by id
  std::vector<std::uint32_t> order;     // ids, painted in this order (farthest first)
  std::vector<DepthSortEvent> events;   // when traced
  std::size_t splits = 0, moves = 0;
};

DepthSortResult depth_sort(std::span<const ScreenPolygon> polygons, bool trace = false);

// Whether the projections of two convex polygons on the window overlap with positive area
// (separating-axis test on their edges).
bool projections_overlap(const ScreenPolygon& a, const ScreenPolygon& b) noexcept;

}  // namespace facet::hsr
