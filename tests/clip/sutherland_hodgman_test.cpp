// Sutherland–Hodgman on known cases and against Clipper (libpolyclipping) on random concave
// polygons, by area and by point membership.
#include "facet/clip/sutherland_hodgman.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>
#include <polyclipping/clipper.hpp>

#include "clip/clipper_paths.hpp"
#include "facet/core/error.hpp"

namespace facet::clip {
namespace {

bool inside_even_odd(std::span<const glm::dvec2> poly, glm::dvec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const glm::dvec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

double distance_to_outline(std::span<const glm::dvec2> poly, glm::dvec2 p) {
  double best = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()], ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(p - (a + t * ab)));
  }
  return best;
}

// A random star-shaped polygon around `centre`: usually concave, never self-intersecting.
Polygon random_star(std::mt19937& rng, glm::dvec2 centre, double radius, int n) {
  std::uniform_real_distribution<double> r(0.2 * radius, radius);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    const double len = r(rng);
    p.push_back(centre + len * glm::dvec2(std::cos(a), std::sin(a)));
  }
  return p;
}

TEST(SutherlandHodgman, SquareCutByTheWindow) {
  const Polygon square = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  const Polygon out = sutherland_hodgman(square, ClipWindow::make(0, 0, 10, 10));
  ASSERT_EQ(out.size(), 4u);
  EXPECT_DOUBLE_EQ(signed_area(out) / 2, 25);
  EXPECT_TRUE(sutherland_hodgman(square, ClipWindow::make(6, 6, 10, 10)).empty());
  // Entirely inside: unchanged.
  EXPECT_EQ(sutherland_hodgman(square, ClipWindow::make(-10, -10, 10, 10)), square);
}

TEST(SutherlandHodgman, TraceShowsEachEdgeStage) {
  Trace trace;
  const Polygon tri = {{-5, 0}, {5, 0}, {0, 20}};
  sutherland_hodgman(tri, ClipWindow::make(-10, 0, 10, 10), &trace);
  ASSERT_EQ(trace.steps().size(), 4u);
  EXPECT_EQ(trace.steps()[2].label, "edge 3");
  EXPECT_NE(trace.steps()[2].detail.find("4 vertices"), std::string::npos) << trace.to_text();
}

TEST(SutherlandHodgman, ConcaveSubjectLeavesNoSpikes) {
  // A U shape whose two arms are cut off by the window's top: the pieces are joined along the
  // top edge, and no vertex doubles back on itself.
  const Polygon u = {{0, 0}, {9, 0}, {9, 9}, {6, 9}, {6, 3}, {3, 3}, {3, 9}, {0, 9}};
  const Polygon out = sutherland_hodgman(u, ClipWindow::make(-1, -1, 10, 5));
  EXPECT_DOUBLE_EQ(signed_area(out) / 2, 9 * 5 - 3 * 2);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_NE(out[i], out[(i + 1) % out.size()]);
}

TEST(SutherlandHodgman, DegenerateInputs) {
  const Polygon repeated = {{1, 1}, {1, 1}, {4, 1}, {4, 4}, {4, 4}, {1, 4}};
  EXPECT_EQ(sutherland_hodgman(repeated, ClipWindow::make(0, 0, 10, 10)).size(), 4u);
  const Polygon flat = {{1, 1}, {2, 2}, {3, 3}};
  EXPECT_TRUE(sutherland_hodgman(flat, ClipWindow::make(0, 0, 10, 10)).empty());
  EXPECT_TRUE(sutherland_hodgman(Polygon{}, ClipWindow::make(0, 0, 10, 10)).empty());
  const Polygon bad = {{1, 1}, {NAN, 2}, {3, 1}};
  EXPECT_THROW(sutherland_hodgman(bad, ClipWindow::make(0, 0, 10, 10)), Error);
}

TEST(SutherlandHodgman, AgreesWithClipperOnRandomPolygons) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int n = 0; n < 300; ++n) {
    const Polygon subject = random_star(rng, {u(rng), u(rng)}, 6, 5 + n % 20);
    // The clip window: a random convex polygon (a random star's convex hull would do; a regular
    // polygon with a random rotation and size is simpler and always convex).
    const int sides = 3 + n % 6;
    const double rot = u(rng), radius = 3 + std::abs(u(rng));
    const glm::dvec2 centre{u(rng) / 2, u(rng) / 2};
    Polygon clip_poly;
    for (int i = 0; i < sides; ++i) {
      const double a = rot + 2 * std::numbers::pi * i / sides;
      clip_poly.push_back(centre + radius * glm::dvec2(std::cos(a), std::sin(a)));
    }
    const Polygon ours = sutherland_hodgman(subject, ConvexWindow(clip_poly));

    ClipperLib::Clipper clipper;
    clipper.AddPath(oracle::to_path(subject), ClipperLib::ptSubject, true);
    clipper.AddPath(oracle::to_path(clip_poly), ClipperLib::ptClip, true);
    ClipperLib::Paths theirs;
    clipper.Execute(ClipperLib::ctIntersection, theirs, ClipperLib::pftNonZero,
                    ClipperLib::pftNonZero);
    double their_area = 0;
    for (const auto& path : theirs)
      their_area += ClipperLib::Area(path) / (oracle::kScale * oracle::kScale);
    ASSERT_NEAR(signed_area(ours) / 2, their_area, 1e-4) << "case " << n;

    for (int k = 0; k < 100; ++k) {
      const glm::dvec2 p{u(rng) * 2, u(rng) * 2};
      if (!ours.empty() && distance_to_outline(ours, p) < 1e-4) continue;
      bool in_theirs = false;
      for (const auto& path : theirs) {
        in_theirs =
            in_theirs ^ (ClipperLib::PointInPolygon(
                             {static_cast<ClipperLib::cInt>(std::llround(p.x * oracle::kScale)),
                              static_cast<ClipperLib::cInt>(std::llround(p.y * oracle::kScale))},
                             path) != 0);
      }
      const bool in_ours = !ours.empty() && inside_even_odd(ours, p);
      ASSERT_EQ(in_ours, in_theirs) << "case " << n << " point (" << p.x << ", " << p.y << ")";
    }
  }
}

}  // namespace
}  // namespace facet::clip
