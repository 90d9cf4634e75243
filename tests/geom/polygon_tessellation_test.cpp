// Polygon tessellation: the triangles cover exactly the points the winding rule calls inside,
// once each (checked against the input's winding number at sample points, for random
// self-crossing contours under every rule), the boundary edges are the ones with outside across
// them, crossings blend their sources into their position, and the worked cases (a square with a
// hole, the pentagram under each rule, shared edges, touching holes) come out as drawn.
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/polygon_tessellation.hpp"

namespace facet::geom {
namespace {

using glm::dvec2;

struct Polygon {
  std::vector<dvec2> points;
  std::vector<int> sizes;
  void add(std::vector<dvec2> contour) {
    points.insert(points.end(), contour.begin(), contour.end());
    sizes.push_back(static_cast<int>(contour.size()));
  }
  PolygonTessellation tessellate(WindingRule rule) const {
    return tessellate_polygon(points, sizes, rule);
  }
};

double orient(dvec2 a, dvec2 b, dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The input's winding number at p.
int winding(const Polygon& polygon, dvec2 p) {
  int w = 0, first = 0;
  for (const int size : polygon.sizes) {
    for (int k = 0; k < size; ++k) {
      const dvec2 a = polygon.points[static_cast<std::size_t>(first + k)];
      const dvec2 b = polygon.points[static_cast<std::size_t>(first + (k + 1) % size)];
      if (a.y <= p.y && p.y < b.y && orient(a, b, p) > 0) ++w;
      if (b.y <= p.y && p.y < a.y && orient(b, a, p) > 0) --w;
    }
    first += size;
  }
  return w;
}

dvec2 position(const Polygon& polygon, const PolygonTessellation& t, int v) {
  const std::size_t n = polygon.points.size();
  const std::size_t i = static_cast<std::size_t>(v);
  return i < n ? polygon.points[i] : t.crossings[i - n].position;
}

// How many triangles hold p strictly inside.
int covering(const Polygon& polygon, const PolygonTessellation& t, dvec2 p) {
  int count = 0;
  for (const auto& tri : t.triangles) {
    const dvec2 a = position(polygon, t, tri[0]), b = position(polygon, t, tri[1]),
                c = position(polygon, t, tri[2]);
    if (orient(a, b, p) > 0 && orient(b, c, p) > 0 && orient(c, a, p) > 0) ++count;
  }
  return count;
}

double area(const Polygon& polygon, const PolygonTessellation& t) {
  double sum = 0;
  for (const auto& tri : t.triangles)
    sum += orient(position(polygon, t, tri[0]), position(polygon, t, tri[1]),
                  position(polygon, t, tri[2])) /
           2;
  return sum;
}

double distance_to_edges(const Polygon& polygon, dvec2 p) {
  double d = INFINITY;
  int first = 0;
  for (const int size : polygon.sizes) {
    for (int k = 0; k < size; ++k) {
      const dvec2 a = polygon.points[static_cast<std::size_t>(first + k)];
      const dvec2 b = polygon.points[static_cast<std::size_t>(first + (k + 1) % size)];
      const double s = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
      d = std::min(d, glm::length(p - (a + s * (b - a))));
    }
    first += size;
  }
  return d;
}

// Every sample point away from the edges is covered once where the rule says inside and not at
// all elsewhere; every triangle is counter-clockwise; a marked edge has outside across it and an
// unmarked one inside.
void expect_exact_cover(const Polygon& polygon, WindingRule rule, std::mt19937& rng) {
  const PolygonTessellation t = polygon.tessellate(rule);
  std::uniform_real_distribution<double> coordinate(-1.2, 1.2);
  for (int k = 0; k < 2000; ++k) {
    const dvec2 p(coordinate(rng), coordinate(rng));
    if (distance_to_edges(polygon, p) < 1e-6) continue;
    ASSERT_EQ(covering(polygon, t, p), winding_inside(rule, winding(polygon, p)) ? 1 : 0)
        << "at " << p.x << ", " << p.y;
  }
  // Edges by their ends: an inner edge is two triangles' (opposite ways), a boundary one is one's.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& tri : t.triangles)
    for (int e = 0; e < 3; ++e)
      ++edges[{tri[static_cast<std::size_t>(e)], tri[static_cast<std::size_t>((e + 1) % 3)]}];
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {
    const auto& tri = t.triangles[i];
    const dvec2 c[3] = {position(polygon, t, tri[0]), position(polygon, t, tri[1]),
                        position(polygon, t, tri[2])};
    ASSERT_GT(orient(c[0], c[1], c[2]), 0);
    for (std::size_t e = 0; e < 3; ++e) {
      const bool marked = t.boundary_edges[i][e];
      EXPECT_EQ(marked, !edges.contains({tri[(e + 1) % 3], tri[e]}))
          << "triangle " << i << " edge " << e;
      if (!marked) continue;
      const dvec2 a = c[e], b = c[(e + 1) % 3];
      const dvec2 out = glm::normalize(dvec2(b.y - a.y, a.x - b.x));
      EXPECT_FALSE(winding_inside(rule, winding(polygon, 0.5 * (a + b) + 1e-7 * out)))
          << "triangle " << i << " edge " << e;
    }
  }
}

constexpr WindingRule kRules[] = {WindingRule::kOdd, WindingRule::kNonZero, WindingRule::kPositive,
                                  WindingRule::kNegative, WindingRule::kAbsGeqTwo};

Polygon pentagram() {
  Polygon star;
  std::vector<dvec2> points;
  for (int k = 0; k < 5; ++k) {
    const double a = std::numbers::pi / 2 + 2 * std::numbers::pi * (2 * k) / 5;
    points.emplace_back(std::cos(a), std::sin(a));
  }
  star.add(points);
  return star;
}

TEST(PolygonTessellation, WindingRulesAsGluDefinesThem) {
  EXPECT_TRUE(winding_inside(WindingRule::kOdd, -3));
  EXPECT_FALSE(winding_inside(WindingRule::kOdd, 2));
  EXPECT_TRUE(winding_inside(WindingRule::kNonZero, -1));
  EXPECT_FALSE(winding_inside(WindingRule::kPositive, -1));
  EXPECT_TRUE(winding_inside(WindingRule::kNegative, -1));
  EXPECT_TRUE(winding_inside(WindingRule::kAbsGeqTwo, -2));
  EXPECT_FALSE(winding_inside(WindingRule::kAbsGeqTwo, 1));
}

TEST(PolygonTessellation, ASquareIsTwoTrianglesWithItsFourSidesMarked) {
  Polygon square;
  square.add({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const PolygonTessellation t = square.tessellate(WindingRule::kOdd);
  ASSERT_EQ(t.triangles.size(), 2u);
  EXPECT_DOUBLE_EQ(area(square, t), 1);
  EXPECT_TRUE(t.crossings.empty());
  int marked = 0;
  for (const auto& flags : t.boundary_edges) marked += flags[0] + flags[1] + flags[2];
  EXPECT_EQ(marked, 4);
  ASSERT_EQ(t.contours.size(), 1u);
  EXPECT_EQ(t.contours[0].size(), 4u);
  // Clockwise, it is inside only under the negative rule.
  Polygon clockwise;
  clockwise.add({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_TRUE(clockwise.tessellate(WindingRule::kPositive).triangles.empty());
  EXPECT_DOUBLE_EQ(area(clockwise, clockwise.tessellate(WindingRule::kNegative)), 1);
}

TEST(PolygonTessellation, AHoleLeavesItsAreaOutAndItsLoopRunsClockwise) {
  Polygon frame;
  frame.add({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  frame.add({{-0.5, -0.5}, {-0.5, 0.5}, {0.5, 0.5}, {0.5, -0.5}});
  const PolygonTessellation t = frame.tessellate(WindingRule::kOdd);
  EXPECT_NEAR(area(frame, t), 3, 1e-12);
  ASSERT_EQ(t.contours.size(), 2u);
  // No triangle crosses the hole; the bridge's edges are not marked.
  int marked = 0;
  for (const auto& flags : t.boundary_edges) marked += flags[0] + flags[1] + flags[2];
  EXPECT_EQ(marked, 8);
  std::mt19937 rng(1);
  for (const WindingRule rule : kRules) expect_exact_cover(frame, rule, rng);
}

TEST(PolygonTessellation, ThePentagramUnderEachRule) {
  const Polygon star = pentagram();
  // The five points have winding number 1 and the pentagon in the middle 2.
  const double r = std::cos(2 * std::numbers::pi / 5) / std::cos(std::numbers::pi / 5);
  const double inner = 2.5 * r * r * std::sin(2 * std::numbers::pi / 5);
  const double whole = 5 * r * std::sin(std::numbers::pi / 5);  // ten triangles from the centre
  const PolygonTessellation odd = star.tessellate(WindingRule::kOdd);
  EXPECT_EQ(odd.crossings.size(), 5u);
  EXPECT_NEAR(area(star, odd), whole - inner, 1e-9);
  EXPECT_NEAR(area(star, star.tessellate(WindingRule::kNonZero)), whole, 1e-9);
  EXPECT_NEAR(area(star, star.tessellate(WindingRule::kAbsGeqTwo)), inner, 1e-9);
  EXPECT_TRUE(star.tessellate(WindingRule::kNegative).triangles.empty());
  // The crossings blend their sources into their positions.
  for (const CrossingVertex& c : odd.crossings) {
    dvec2 blend(0);
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      blend += c.weights[static_cast<std::size_t>(k)] *
               star.points[static_cast<std::size_t>(c.sources[static_cast<std::size_t>(k)])];
      sum += c.weights[static_cast<std::size_t>(k)];
    }
    EXPECT_NEAR(sum, 1, 1e-12);
    EXPECT_NEAR(blend.x, c.position.x, 1e-12);
    EXPECT_NEAR(blend.y, c.position.y, 1e-12);
    EXPECT_NEAR(glm::length(c.position), r, 1e-12);
  }
  std::mt19937 rng(2);
  for (const WindingRule rule : kRules) expect_exact_cover(star, rule, rng);
}

TEST(PolygonTessellation, SharedEdgesTouchingHolesAndRepeatedVertices) {
  std::mt19937 rng(3);
  // Two squares sharing a side: one rectangle under the non-zero rule, the side inside it.
  Polygon pair;
  pair.add({{-1, 0}, {0, 0}, {0, 1}, {-1, 1}});
  pair.add({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_NEAR(area(pair, pair.tessellate(WindingRule::kNonZero)), 2, 1e-12);
  EXPECT_EQ(pair.tessellate(WindingRule::kNonZero).contours.size(), 1u);
  for (const WindingRule rule : kRules) expect_exact_cover(pair, rule, rng);
  // A hole touching the outside at a corner of its own, on the middle of the outer side.
  Polygon notch;
  notch.add({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  notch.add({{0, -1}, {-0.5, 0}, {0.5, 0}});
  EXPECT_NEAR(area(notch, notch.tessellate(WindingRule::kOdd)), 4 - 0.5, 1e-12);
  for (const WindingRule rule : kRules) expect_exact_cover(notch, rule, rng);
  // A contour passing through one vertex twice (a figure eight), and repeated points.
  Polygon eight;
  eight.add({{0, 0}, {1, -1}, {1, 1}, {0, 0}, {0, 0}, {-1, 1}, {-1, -1}});
  EXPECT_NEAR(area(eight, eight.tessellate(WindingRule::kNonZero)), 2, 1e-12);
  for (const WindingRule rule : kRules) expect_exact_cover(eight, rule, rng);
  // Overlapping collinear sides in opposite directions cancel.
  Polygon overlap;
  overlap.add({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  overlap.add({{0.5, 0}, {0.5, -1}, {1.5, -1}, {1.5, 0}});
  EXPECT_NEAR(area(overlap, overlap.tessellate(WindingRule::kOdd)), 3, 1e-12);
  for (const WindingRule rule : kRules) expect_exact_cover(overlap, rule, rng);
  // An island inside a hole.
  Polygon island;
  island.add({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  island.add({{-0.8, -0.8}, {-0.8, 0.8}, {0.8, 0.8}, {0.8, -0.8}});
  island.add({{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}});
  EXPECT_NEAR(area(island, island.tessellate(WindingRule::kOdd)), 4 - 2.56 + 0.36, 1e-12);
  for (const WindingRule rule : kRules) expect_exact_cover(island, rule, rng);
}

TEST(PolygonTessellation, RandomSelfCrossingContoursAreCoveredExactly) {
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  std::uniform_int_distribution<int> count(3, 12), contours(1, 3);
  for (int trial = 0; trial < 60; ++trial) {
    Polygon polygon;
    for (int c = contours(rng); c > 0; --c) {
      std::vector<dvec2> points(static_cast<std::size_t>(count(rng)));
      for (dvec2& p : points) p = {coordinate(rng), coordinate(rng)};
      polygon.add(points);
    }
    for (const WindingRule rule : kRules) {
      SCOPED_TRACE(testing::Message() << "trial " << trial << " rule " << static_cast<int>(rule));
      expect_exact_cover(polygon, rule, rng);
    }
  }
}

// Vertices on a coarse grid: shared vertices, edges through vertices, overlapping sides.
TEST(PolygonTessellation, DegenerateGridContoursAreCoveredExactly) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(-2, 2), count(3, 9), contours(1, 3);
  for (int trial = 0; trial < 80; ++trial) {
    Polygon polygon;
    for (int c = contours(rng); c > 0; --c) {
      std::vector<dvec2> points(static_cast<std::size_t>(count(rng)));
      for (dvec2& p : points) p = dvec2(coordinate(rng), coordinate(rng)) / 2.0;
      polygon.add(points);
    }
    for (const WindingRule rule : kRules) {
      SCOPED_TRACE(testing::Message() << "trial " << trial << " rule " << static_cast<int>(rule));
      expect_exact_cover(polygon, rule, rng);
    }
  }
}

TEST(PolygonTessellation, RejectsBadInput) {
  const std::vector<dvec2> points = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_THROW(tessellate_polygon(points, std::vector<int>{2}, WindingRule::kOdd), Error);
  EXPECT_THROW(tessellate_polygon(points, std::vector<int>{4, -1}, WindingRule::kOdd), Error);
  const std::vector<dvec2> bad = {{0, 0}, {NAN, 0}, {0, 1}};
  EXPECT_THROW(tessellate_polygon(bad, std::vector<int>{3}, WindingRule::kOdd), Error);
  // Fewer than three vertices enclose nothing.
  EXPECT_TRUE(tessellate_polygon(std::span(points).first(2), std::vector<int>{2}, WindingRule::kOdd)
                  .triangles.empty());
}

}  // namespace
}  // namespace facet::geom
