// Weiler–Atherton on known cases (pieces, holes, degenerate contacts) and against Clipper on
// random concave polygons.
#include "facet/clip/weiler_atherton.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <polyclipping/clipper.hpp>

#include "clip/clipper_paths.hpp"
#include "facet/core/error.hpp"

namespace facet::clip {
namespace {

Polygon rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Perturbation moves results by ~1e-10 of the size; areas are good to 1e-6.
constexpr double kAreaEps = 1e-6;

TEST(WeilerAtherton, OverlappingSquares) {
  const Contours out = weiler_atherton({rect(0, 0, 10, 10)}, {rect(5, 5, 15, 15)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(contours_area(out), 25, kAreaEps);
  EXPECT_TRUE(inside_contours(out, {7, 7}));
  EXPECT_FALSE(inside_contours(out, {3, 3}));
}

TEST(WeilerAtherton, ConcaveSubjectGivesSeveralPieces) {
  // A U whose arms rise above y = 5; clipping to the band 5 < y < 8 leaves the two arms.
  const Polygon u = {{0, 0}, {9, 0}, {9, 9}, {6, 9}, {6, 3}, {3, 3}, {3, 9}, {0, 9}};
  const Contours out = weiler_atherton({u}, {rect(-1, 5, 10, 8)});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(contours_area(out), 2 * 3 * 3, kAreaEps);
  EXPECT_TRUE(inside_contours(out, {1, 6}));
  EXPECT_TRUE(inside_contours(out, {8, 6}));
  EXPECT_FALSE(inside_contours(out, {4.5, 6}));
  // The same with the concave polygon as the clip polygon.
  EXPECT_NEAR(contours_area(weiler_atherton({rect(-1, 5, 10, 8)}, {u})), 18, kAreaEps);
}

TEST(WeilerAtherton, HolesSurviveAndCut) {
  const Contours ring = {rect(0, 0, 10, 10), rect(3, 3, 7, 7)};  // orientation is fixed on input
  // A clip polygon covering everything keeps the hole.
  Contours out = weiler_atherton(ring, {rect(-5, -5, 15, 15)});
  EXPECT_NEAR(contours_area(out), 100 - 16, kAreaEps);
  EXPECT_FALSE(inside_contours(out, {5, 5}));
  // A clip polygon across the hole: the right half of the ring.
  out = weiler_atherton(ring, {rect(5, -5, 15, 15)});
  EXPECT_NEAR(contours_area(out), 50 - 8, kAreaEps);
  EXPECT_TRUE(inside_contours(out, {8, 5}));
  EXPECT_FALSE(inside_contours(out, {6, 5}));
  // A clip polygon inside the hole leaves nothing; one inside the ring's body is kept whole.
  EXPECT_TRUE(weiler_atherton(ring, {rect(4, 4, 6, 6)}).empty());
  EXPECT_NEAR(contours_area(weiler_atherton(ring, {rect(1, 1, 2, 2)})), 1, kAreaEps);
}

TEST(WeilerAtherton, DegenerateContacts) {
  // Shared edges along y = 0 and y = 10, a vertex on an edge, and identical polygons.
  EXPECT_NEAR(contours_area(weiler_atherton({rect(0, 0, 10, 10)}, {rect(5, 0, 15, 10)})), 50,
              kAreaEps);
  const Polygon tri = {{5, 0}, {10, 5}, {5, 10}};  // its vertices touch the square's edges
  EXPECT_NEAR(contours_area(weiler_atherton({rect(0, 0, 10, 10)}, {tri})), 25, kAreaEps);
  EXPECT_NEAR(contours_area(weiler_atherton({rect(0, 0, 10, 10)}, {rect(0, 0, 10, 10)})), 100,
              kAreaEps);
  // Disjoint, touching at one corner.
  EXPECT_NEAR(contours_area(weiler_atherton({rect(0, 0, 1, 1)}, {rect(1, 1, 2, 2)})), 0, kAreaEps);
}

TEST(WeilerAtherton, ContainmentWithoutCrossings) {
  EXPECT_NEAR(contours_area(weiler_atherton({rect(2, 2, 3, 3)}, {rect(0, 0, 10, 10)})), 1,
              kAreaEps);
  EXPECT_NEAR(contours_area(weiler_atherton({rect(0, 0, 10, 10)}, {rect(2, 2, 3, 3)})), 1,
              kAreaEps);
  EXPECT_TRUE(weiler_atherton({rect(0, 0, 1, 1)}, {rect(5, 5, 6, 6)}).empty());
}

TEST(WeilerAtherton, BadInput) {
  EXPECT_THROW(weiler_atherton({{{0, 0}, {1, 1}}}, {rect(0, 0, 1, 1)}), Error);
  EXPECT_THROW(weiler_atherton({rect(0, 0, 1, 1)}, {{{0, 0}, {NAN, 1}, {1, 0}}}), Error);
  EXPECT_THROW(weiler_atherton({{{0, 0}, {1, 1}, {2, 2}}}, {rect(0, 0, 1, 1)}), Error);
}

TEST(WeilerAtherton, TraceListsCrossingsAndContours) {
  Trace trace;
  weiler_atherton({rect(0, 0, 10, 10)}, {rect(5, 5, 15, 15)}, &trace);
  ASSERT_GE(trace.steps().size(), 3u);
  EXPECT_EQ(trace.steps()[0].label, "crossings");
  EXPECT_EQ(trace.steps()[0].values[0].value, 2);
}

// Random star-shaped polygons (concave, simple) against each other, compared with Clipper: the
// vertices at jittered angles.
Polygon random_jittered_star(std::mt19937& rng, glm::dvec2 centre, double radius, int n) {
  std::uniform_real_distribution<double> r(0.25 * radius, radius), jitter(-0.3, 0.3);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * (i + 0.5 + jitter(rng)) / n;
    p.push_back(centre + r(rng) * glm::dvec2(std::cos(a), std::sin(a)));
  }
  return p;
}

TEST(WeilerAtherton, AgreesWithClipperOnRandomConcavePolygons) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-3, 3);
  int pieces = 0;
  for (int n = 0; n < 300; ++n) {
    const Polygon s = random_jittered_star(rng, {u(rng), u(rng)}, 5, 5 + n % 17);
    const Polygon c = random_jittered_star(rng, {u(rng), u(rng)}, 5, 4 + n % 13);
    const Contours ours = weiler_atherton({s}, {c});
    pieces += static_cast<int>(ours.size());

    ClipperLib::Clipper clipper;
    clipper.AddPath(oracle::to_path(s), ClipperLib::ptSubject, true);
    clipper.AddPath(oracle::to_path(c), ClipperLib::ptClip, true);
    ClipperLib::Paths theirs;
    clipper.Execute(ClipperLib::ctIntersection, theirs, ClipperLib::pftNonZero,
                    ClipperLib::pftNonZero);
    double their_area = 0;
    for (const auto& path : theirs)
      their_area += ClipperLib::Area(path) / (oracle::kScale * oracle::kScale);
    ASSERT_NEAR(contours_area(ours), their_area, 1e-4) << "case " << n;
    for (int k = 0; k < 100; ++k) {
      const glm::dvec2 p{u(rng) * 3, u(rng) * 3};
      const ClipperLib::IntPoint ip{
          static_cast<ClipperLib::cInt>(std::llround(p.x * oracle::kScale)),
          static_cast<ClipperLib::cInt>(std::llround(p.y * oracle::kScale))};
      int on_edge = 0;
      bool in_theirs = false;
      for (const auto& path : theirs) {
        const int r = ClipperLib::PointInPolygon(ip, path);
        on_edge |= r == -1;
        in_theirs ^= r != 0;
      }
      if (on_edge) continue;
      ASSERT_EQ(inside_contours(ours, p), in_theirs)
          << "case " << n << " point (" << p.x << ", " << p.y << ")";
    }
  }
  EXPECT_GT(pieces, 300);  // several pieces occur
}

}  // namespace
}  // namespace facet::clip
