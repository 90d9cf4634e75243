// Hidden-surface methods against the z-buffer: identical pictures away from the boundaries of the
// visible regions (where pieces meet, a split or an intersection line can fall on either side of
// a pixel centre), and at most 0.5% of pixels differing at all; the plain painter's algorithm
// failing on interpenetrating and cyclically overlapping polygons, as it must; BSP trees'
// splitting, traversal from any eye and the texts' parallel polygons; back-face culling in object
// space and in window space agreeing.
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/geom/builtin_meshes.hpp"
#include "facet/hsr/back_face.hpp"
#include "facet/hsr/bsp_tree.hpp"
#include "facet/hsr/depth_sort.hpp"
#include "facet/hsr/hsr_renderer.hpp"
#include "facet/hsr/painter.hpp"
#include "facet/hsr/polygon_fill.hpp"
#include "facet/hsr/screen_scene.hpp"
#include "facet/hsr/warnock.hpp"

namespace facet::hsr {
namespace {

// A flat-coloured triangle: every triangle gets its own colour, so colours name the visible one.
ScreenTriangle flat(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec4 color) {
  ScreenTriangle t;
  t.window = {a, b, c};
  t.color = {color, color, color};
  return t;
}

glm::dvec4 palette(std::size_t i) {
  return {static_cast<double>((i * 67) % 251) / 255,
          static_cast<double>((i * 131 + 40) % 251) / 255,
          static_cast<double>((i * 29 + 90) % 251) / 255, 1};
}

struct Agreement {
  int differing = 0, away_from_boundaries = 0, pixels = 0;
};

// Pixels that differ from the reference, and those of them not on a boundary of the reference's
// visible regions (a pixel whose 8 neighbours all show the same colour).
Agreement compare(const ImageRgba8& reference, const ImageRgba8& image) {
  Agreement a;
  a.pixels = reference.width() * reference.height();
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      if (image(x, y) == reference(x, y)) continue;
      ++a.differing;
      bool boundary = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= reference.width() || v >= reference.height()) continue;
          boundary = boundary || !(reference(u, v) == reference(x, y));
        }
      }
      a.away_from_boundaries += !boundary;
    }
  }
  return a;
}

void expect_agrees(const HsrScene& scene, HsrMethod method, const HsrOptions& options = {}) {
  const ImageRgba8 reference = render_hsr(scene, HsrMethod::kZBuffer, options);
  const Agreement a = compare(reference, render_hsr(scene, method, options));
  EXPECT_EQ(a.away_from_boundaries, 0) << to_string(method);
  EXPECT_LE(a.differing, a.pixels / 200) << to_string(method);
}

HsrScene interpenetrating() {
  HsrScene s{120, 90, {0, 0, 0, 1}, {}};
  s.triangles.push_back(flat({10, 10, 0.2}, {110, 20, 0.8}, {50, 80, 0.5}, palette(1)));
  s.triangles.push_back(flat({15, 70, 0.8}, {100, 75, 0.2}, {60, 5, 0.5}, palette(2)));
  return s;
}

// Three bars, each over the next and under the previous: no order paints them right.
HsrScene cyclic() {
  HsrScene s{120, 120, {0, 0, 0, 1}, {}};
  const double pi = 3.14159265358979;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * pi * k / 3;
    const glm::dvec2 c(60 + 10 * std::cos(a), 60 + 10 * std::sin(a)),
        d(std::cos(a + pi / 2), std::sin(a + pi / 2));
    const glm::dvec2 side(-d.y, d.x);
    // Depth rises along the bar: its start is near, its end far.
    const glm::dvec2 p0 = c - 50.0 * d - 8.0 * side, p1 = c + 50.0 * d - 8.0 * side,
                     p2 = c + 50.0 * d + 8.0 * side, p3 = c - 50.0 * d + 8.0 * side;
    s.triangles.push_back(
        flat({p0, 0.2}, {p1, 0.8}, {p2, 0.8}, palette(3 + static_cast<std::size_t>(k))));
    s.triangles.push_back(
        flat({p0, 0.2}, {p2, 0.8}, {p3, 0.2}, palette(3 + static_cast<std::size_t>(k))));
  }
  return s;
}

// A polygon in front of a larger one (nested in its projection), and overlapping polygons in one
// plane of constant depth, where the z-buffer keeps the first drawn: every method must too.
HsrScene nested_and_coplanar() {
  HsrScene s{120, 90, {0, 0, 0, 1}, {}};
  s.triangles.push_back(flat({5, 5, 0.6}, {115, 10, 0.7}, {60, 85, 0.65}, palette(1)));
  s.triangles.push_back(flat({40, 30, 0.3}, {80, 32, 0.32}, {60, 60, 0.31}, palette(2)));
  s.triangles.push_back(flat({10, 50, 0.5}, {70, 50, 0.5}, {40, 88, 0.5}, palette(3)));
  s.triangles.push_back(flat({30, 45, 0.5}, {100, 55, 0.5}, {60, 89, 0.5}, palette(4)));
  return s;
}

// Random triangles over 200 × 150 with legs up to `leg` (300 of 50 px lie about three deep), each
// tilted in depth by up to ±0.1.
// Polygons with vertices and horizontal and vertical edges on pixel centres, where the fill
// rule's ties decide.
HsrScene on_pixel_centres() {
  HsrScene s{60, 40, {0, 0, 0, 1}, {}};
  s.triangles.push_back(flat({5.5, 5.5, 0.5}, {30.5, 5.5, 0.5}, {30.5, 30.5, 0.5}, palette(1)));
  s.triangles.push_back(flat({5.5, 5.5, 0.5}, {30.5, 30.5, 0.5}, {5.5, 30.5, 0.5}, palette(2)));
  s.triangles.push_back(flat({20.5, 10.5, 0.3}, {50.5, 10.5, 0.7}, {35.5, 35.5, 0.5}, palette(3)));
  s.triangles.push_back(flat({40.5, 2.5, 0.2}, {55.5, 20.5, 0.2}, {40.5, 38.5, 0.2}, palette(4)));
  return s;
}

HsrScene random_triangles(int count, unsigned seed, double leg = 50) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0, 200), y(0, 150), z(0.05, 0.95), r(-leg / 2, leg / 2);
  HsrScene s{200, 150, {0, 0, 0, 1}, {}};
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 c(x(rng), y(rng), z(rng));
    // Each vertex offset by up to ±leg/2 in x and y and ±0.1 in depth.
    const auto vertex = [&] {
      const double dx = r(rng), dy = r(rng), dz = r(rng);
      return c + glm::dvec3(dx, dy, 0.2 * dz / leg);
    };
    const glm::dvec3 a = vertex(), b = vertex(), d = vertex();
    s.triangles.push_back(flat(a, b, d, palette(static_cast<std::size_t>(i))));
  }
  return s;
}

HsrScene projected(const geom::Mesh& mesh, bool flat_colors) {
  HsrScene s{160, 120, {0, 0, 0, 1}, {}};
  const glm::dmat4 mvp = glm::perspective(glm::radians(45.0), 160.0 / 120, 0.5, 10.0) *
                         glm::lookAt(glm::dvec3(1.6, 1.2, 2.2), glm::dvec3(0), glm::dvec3(0, 1, 0));
  if (!flat_colors) {
    add_mesh(s, mesh, mvp);
    return s;
  }
  // One colour per triangle: each triangle's own vertices.
  geom::Mesh split;
  std::vector<glm::dvec4> colors;
  for (std::size_t t = 0; t < mesh.indices.size(); ++t) {
    split.positions.push_back(mesh.positions[mesh.indices[t]]);
    split.indices.push_back(static_cast<std::uint32_t>(t));
    colors.push_back(palette(t / 3));
  }
  add_mesh(s, split, mvp, colors);
  return s;
}

// The image-order methods decide each pixel at its centre, as the z-buffer does: the same
// picture exactly.
TEST(Hsr, ImageOrderMethodsAreTheZBufferExactly) {
  for (const HsrScene& s : {interpenetrating(), cyclic(), nested_and_coplanar(), on_pixel_centres(),
                            random_triangles(300, 1), random_triangles(3000, 4, 16),
                            projected(geom::uv_sphere(16, 8), false)}) {
    const ImageRgba8 z = render_hsr(s, HsrMethod::kZBuffer);
    for (HsrMethod m : {HsrMethod::kRayCast, HsrMethod::kWarnock, HsrMethod::kScanline})
      EXPECT_EQ(compare(z, render_hsr(s, m)).differing, 0) << to_string(m);
  }
}

TEST(Warnock, DecisionsAndSubdivision) {
  HsrScene s{64, 64, {0, 0, 0, 1}, {}};
  // A big square behind, a small triangle in front of it.
  s.triangles.push_back(flat({-10, -10, 0.8}, {80, -10, 0.8}, {80, 80, 0.8}, palette(1)));
  s.triangles.push_back(flat({-10, -10, 0.8}, {80, 80, 0.8}, {-10, 80, 0.8}, palette(1)));
  s.triangles.push_back(flat({20, 20, 0.2}, {40, 22, 0.2}, {30, 40, 0.2}, palette(2)));
  const PolygonSet set = polygons_of(s);
  const WarnockResult r = render_warnock(s, set, true);
  ASSERT_FALSE(r.areas.empty());
  EXPECT_EQ(r.areas[0].decision, WarnockDecision::kSubdivided);  // the whole window
  int nearest = 0, pixels = 0, max_depth = 0;
  for (const WarnockArea& a : r.areas) {
    nearest += a.decision == WarnockDecision::kNearest;
    pixels += a.decision == WarnockDecision::kPixel;
    max_depth = std::max(max_depth, a.depth);
  }
  EXPECT_GT(nearest, 0);    // (d): the square in front of nothing but itself… and the triangle
  EXPECT_GT(pixels, 0);     // the triangle's edges go down to pixels
  EXPECT_EQ(max_depth, 6);  // 64 → 1 in six halvings
  EXPECT_EQ(compare(render_hsr(s, HsrMethod::kZBuffer), r.image).differing, 0);
  ImageRgba8 shown = r.image;
  draw_subdivision(shown, r.areas);
  EXPECT_GT(compare(r.image, shown).differing, 0);
}

TEST(Hsr, BspAgreesWithTheZBuffer) {
  for (BspHeuristic h :
       {BspHeuristic::kFirst, BspHeuristic::kFewestSplits, BspHeuristic::kBalanced}) {
    HsrOptions o;
    o.bsp = h;
    expect_agrees(interpenetrating(), HsrMethod::kBsp, o);
    expect_agrees(cyclic(), HsrMethod::kBsp, o);
    expect_agrees(random_triangles(300, 2), HsrMethod::kBsp, o);
    expect_agrees(nested_and_coplanar(), HsrMethod::kBsp, o);
    expect_agrees(on_pixel_centres(), HsrMethod::kBsp, o);
    expect_agrees(projected(geom::uv_sphere(16, 8), true), HsrMethod::kBsp, o);
  }
}

TEST(Hsr, DepthSortAgreesWithTheZBuffer) {
  expect_agrees(interpenetrating(), HsrMethod::kDepthSort);
  expect_agrees(cyclic(), HsrMethod::kDepthSort);
  expect_agrees(random_triangles(300, 3), HsrMethod::kDepthSort);
  // A few thousand, about three deep.
  expect_agrees(random_triangles(3000, 5, 16), HsrMethod::kDepthSort);
  expect_agrees(random_triangles(3000, 5, 16), HsrMethod::kBsp);
  expect_agrees(nested_and_coplanar(), HsrMethod::kDepthSort);
  expect_agrees(on_pixel_centres(), HsrMethod::kDepthSort);
  expect_agrees(nested_and_coplanar(), HsrMethod::kPainter);
  expect_agrees(projected(geom::uv_sphere(16, 8), true), HsrMethod::kDepthSort);
  expect_agrees(projected(geom::color_cube(), false), HsrMethod::kDepthSort);
}

// The cyclic bars need splits; each decision is in the trace, and every polygon (piece) is
// painted once.
TEST(DepthSort, TheTraceShowsTestsMovesAndSplits) {
  const PolygonSet set = polygons_of(cyclic());
  const DepthSortResult r = depth_sort(set.polygons, true);
  EXPECT_GT(r.splits, 0u);
  std::vector<int> painted(r.polygons.size(), 0);
  for (std::uint32_t i : r.order) ++painted[i];
  for (int n : painted) EXPECT_LE(n, 1);
  int cleared = 0, splits = 0;
  for (const DepthSortEvent& e : r.events) {
    cleared += e.kind == DepthSortEvent::Kind::kCleared;
    splits += e.kind == DepthSortEvent::Kind::kSplit;
  }
  EXPECT_GT(cleared, 0);
  EXPECT_EQ(splits, static_cast<int>(r.splits));
  // Two squares side by side are cleared by their x extents; one behind another by test 3.
  const std::vector<ScreenPolygon> side = {
      {{{0, 0, 0.5}, {10, 0, 0.6}, {10, 10, 0.6}, {0, 10, 0.5}}, 0},
      {{{20, 0, 0.4}, {30, 0, 0.7}, {30, 10, 0.7}, {20, 10, 0.4}}, 1}};
  const DepthSortResult s = depth_sort(side, true);
  ASSERT_FALSE(s.events.empty());
  EXPECT_EQ(s.events[0].test, DepthSortTest::kXExtents);
  // Parallel tilted planes, z = 0.6 + 0.02y behind z = 0.55 + 0.02y, their depth extents
  // overlapping.
  const std::vector<ScreenPolygon> stacked = {
      {{{0, 0, 0.6}, {10, 0, 0.6}, {10, 10, 0.8}, {0, 10, 0.8}}, 0},
      {{{2, 2, 0.59}, {8, 2, 0.59}, {8, 8, 0.71}, {2, 8, 0.71}}, 1}};
  const DepthSortResult t = depth_sort(stacked, true);
  EXPECT_EQ(t.order, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(t.events[0].test, DepthSortTest::kPBehindQPlane);
  EXPECT_EQ(t.splits, 0u);
  EXPECT_FALSE(projections_overlap(side[0], side[1]));
  EXPECT_TRUE(projections_overlap(stacked[0], stacked[1]));
}

TEST(Hsr, ThePlainPainterFailsWhereItMust) {
  // Interpenetration and cycles defeat any one order of whole polygons.
  for (const HsrScene& s : {interpenetrating(), cyclic()}) {
    const Agreement a =
        compare(render_hsr(s, HsrMethod::kZBuffer), render_hsr(s, HsrMethod::kPainter));
    EXPECT_GT(a.away_from_boundaries, 50);
  }
  // A convex object without its back faces is always painted right.
  HsrOptions culled;
  culled.cull_back_faces = true;
  const HsrScene cube = projected(geom::color_cube(), false);
  for (HsrMethod m : {HsrMethod::kPainter, HsrMethod::kBsp, HsrMethod::kRayCast})
    expect_agrees(cube, m, culled);
}

TEST(Hsr, CulledAndUnculledAgreeForClosedObjects) {
  const HsrScene sphere = projected(geom::uv_sphere(24, 12), false);
  HsrOptions culled;
  culled.cull_back_faces = true;
  // Back faces never show on a closed surface: culling changes nothing the z-buffer draws.
  EXPECT_EQ(compare(render_hsr(sphere, HsrMethod::kZBuffer),
                    render_hsr(sphere, HsrMethod::kZBuffer, culled))
                .away_from_boundaries,
            0);
  expect_agrees(sphere, HsrMethod::kBsp);
  expect_agrees(sphere, HsrMethod::kRayCast);
}

TEST(BackFace, ObjectSpaceAndWindowSpaceAgree) {
  const geom::Mesh m = geom::uv_sphere(24, 12);
  const glm::dvec3 eye(1.6, 1.2, 2.2);
  const glm::dmat4 mvp = glm::perspective(glm::radians(45.0), 1.0, 0.5, 10.0) *
                         glm::lookAt(eye, glm::dvec3(0), glm::dvec3(0, 1, 0));
  int front = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const std::array<glm::dvec3, 3> tri = {glm::dvec3(m.positions[m.indices[t]]),
                                           glm::dvec3(m.positions[m.indices[t + 1]]),
                                           glm::dvec3(m.positions[m.indices[t + 2]])};
    geom::Mesh one;
    one.positions = {tri[0], tri[1], tri[2]};
    one.indices = {0, 1, 2};
    HsrScene s{100, 100, {}, {}};
    add_mesh(s, one, mvp);
    ASSERT_EQ(s.triangles.size(), 1u);
    const bool object_space = front_facing(tri, eye);
    // Exactly edge-on faces may go either way; none is here.
    EXPECT_EQ(object_space, front_facing(s.triangles[0])) << t / 3;
    front += object_space;
  }
  EXPECT_GT(front, 0);
  EXPECT_LT(front, static_cast<int>(m.triangle_count()));
}

TEST(BspTree, SplitsTraversalsAndParallelPolygons) {
  // The texts' example: parallel polygons at depths 0.2 … 0.8, in any input order, come out
  // farthest first for an eye in front and nearest first for one behind.
  std::vector<ScreenPolygon> parallel;
  for (double z : {0.5, 0.2, 0.8, 0.35})
    parallel.push_back({{{0, 0, z}, {10, 0, z}, {0, 10, z}}, 0});
  const BspTree t(parallel, BspHeuristic::kFirst);
  EXPECT_EQ(t.splits(), 0u);
  std::vector<double> depths;
  for (std::uint32_t i : t.back_to_front({0, 0, -1, 0}))
    depths.push_back(t.pieces()[i].vertices[0].z);
  EXPECT_EQ(depths, (std::vector<double>{0.8, 0.5, 0.35, 0.2}));
  depths.clear();
  for (std::uint32_t i : t.back_to_front({5, 5, 2, 1}))
    depths.push_back(t.pieces()[i].vertices[0].z);
  EXPECT_EQ(depths, (std::vector<double>{0.2, 0.35, 0.5, 0.8}));
  std::vector<std::uint32_t> ftb = t.front_to_back({0, 0, -1, 0});
  EXPECT_EQ(t.pieces()[ftb.front()].vertices[0].z, 0.2);
  // A polygon through another's plane is split into two pieces that share the cut exactly.
  std::vector<ScreenPolygon> crossing = {{{{0, 0, 0.5}, {10, 0, 0.5}, {0, 10, 0.5}}, 0},
                                         {{{2, 2, 0.2}, {8, 2, 0.8}, {2, 8, 0.2}}, 1}};
  const BspTree c(crossing, BspHeuristic::kFirst);
  EXPECT_EQ(c.splits(), 1u);
  EXPECT_EQ(c.pieces().size(), 4u);
  const ScreenPolygon &a = c.pieces()[2], &b = c.pieces()[3];
  int shared = 0;
  for (const glm::dvec3& p : a.vertices)
    for (const glm::dvec3& q : b.vertices) shared += p == q;
  EXPECT_EQ(shared, 2);
  EXPECT_EQ(a.source, 1u);
  // Pixel coverage of the two pieces is exactly that of the whole.
  for (double y = 0.5; y < 10; y += 1) {
    for (double x = 0.5; x < 10; x += 1) {
      EXPECT_EQ(covers(crossing[1], x, y), covers(a, x, y) + covers(b, x, y)) << x << " " << y;
    }
  }
}

TEST(PolygonFill, NeighboursCoverSharedEdgesOnce) {
  // A fan of triangles about a pixel centre, its spokes along rows, columns and diagonals of
  // pixel centres.
  std::vector<ScreenPolygon> fan;
  const glm::dvec3 c(10.5, 10.5, 0);
  std::vector<glm::dvec3> rim;
  for (int k = 0; k < 8; ++k) {
    const double a = k * 3.14159265358979 / 4;
    rim.push_back(c + glm::dvec3(6 * std::cos(a), 6 * std::sin(a), 0));
  }
  for (std::size_t k = 0; k < 8; ++k) fan.push_back({{c, rim[k], rim[(k + 1) % 8]}, 0});
  for (int y = 0; y < 21; ++y) {
    for (int x = 0; x < 21; ++x) {
      int n = 0;
      for (const ScreenPolygon& p : fan) n += covers(p, x + 0.5, y + 0.5);
      EXPECT_LE(n, 1);
      if (std::hypot(x + 0.5 - c.x, y + 0.5 - c.y) < 4) {
        EXPECT_EQ(n, 1) << x << " " << y;
      }
    }
  }
}

}  // namespace
}  // namespace facet::hsr
