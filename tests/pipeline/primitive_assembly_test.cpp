#include "facet/pipeline/primitive_assembly.hpp"

#include <set>
#include <utility>

#include <gtest/gtest.h>

namespace facet::pipeline {
namespace {

std::vector<AssembledTriangle> assemble(Primitive p, std::vector<std::uint32_t> indices,
                                        std::optional<std::uint32_t> restart = std::nullopt,
                                        ProvokingVertex provoking = ProvokingVertex::kLast,
                                        QuadDiagonal diagonal = QuadDiagonal::kThroughLast) {
  std::vector<AssembledTriangle> out;
  assemble_triangles(p, indices, restart, provoking, diagonal, out);
  return out;
}

void expect_triangle(const AssembledTriangle& t, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                     std::uint32_t provoking_vertex) {
  EXPECT_EQ(t.v[0], a);
  EXPECT_EQ(t.v[1], b);
  EXPECT_EQ(t.v[2], c);
  EXPECT_EQ(t.v[t.provoking], provoking_vertex);
}

TEST(PrimitiveAssembly, ListsStripsAndFans) {
  const auto list = assemble(Primitive::kTriangles, {0, 1, 2, 3, 4, 5, 6});  // the 7th is dropped
  ASSERT_EQ(list.size(), 2u);
  expect_triangle(list[1], 3, 4, 5, 5);
  // Strips keep one winding: odd triangles swap their first two vertices.
  const auto strip = assemble(Primitive::kTriangleStrip, {0, 1, 2, 3, 4});
  ASSERT_EQ(strip.size(), 3u);
  expect_triangle(strip[0], 0, 1, 2, 2);
  expect_triangle(strip[1], 2, 1, 3, 3);
  expect_triangle(strip[2], 2, 3, 4, 4);
  const auto fan = assemble(Primitive::kTriangleFan, {0, 1, 2, 3});
  ASSERT_EQ(fan.size(), 2u);
  expect_triangle(fan[1], 0, 2, 3, 3);
}

TEST(PrimitiveAssembly, ProvokingVertexConventions) {
  const auto strip =
      assemble(Primitive::kTriangleStrip, {0, 1, 2, 3}, std::nullopt, ProvokingVertex::kFirst);
  EXPECT_EQ(strip[0].v[strip[0].provoking], 0u);
  EXPECT_EQ(strip[1].v[strip[1].provoking], 1u);
  const auto fan =
      assemble(Primitive::kTriangleFan, {0, 1, 2, 3}, std::nullopt, ProvokingVertex::kFirst);
  EXPECT_EQ(fan[1].v[fan[1].provoking], 2u);
}

TEST(PrimitiveAssembly, QuadsQuadStripsAndPolygons) {
  // A quad's last vertex provokes both halves; the halves keep the quad's winding.
  const auto quads = assemble(Primitive::kQuads, {0, 1, 2, 3});
  ASSERT_EQ(quads.size(), 2u);
  expect_triangle(quads[0], 0, 1, 3, 3);
  expect_triangle(quads[1], 1, 2, 3, 3);
  // Without flat varyings, through the first vertex, keeping the winding and the outline.
  const auto smooth = assemble(Primitive::kQuads, {0, 1, 2, 3}, std::nullopt,
                               ProvokingVertex::kLast, QuadDiagonal::kThroughFirst);
  ASSERT_EQ(smooth.size(), 2u);
  expect_triangle(smooth[0], 0, 1, 2, 2);
  expect_triangle(smooth[1], 0, 2, 3, 3);
  EXPECT_EQ(smooth[0].edges, 0b011);
  EXPECT_EQ(smooth[1].edges, 0b110);
  const auto strip = assemble(Primitive::kQuadStrip, {0, 1, 2, 3, 4, 5});
  ASSERT_EQ(strip.size(), 4u);  // two quads: 0 1 3 2 and 2 3 5 4
  expect_triangle(strip[0], 0, 1, 3, 3);
  expect_triangle(strip[1], 0, 3, 2, 3);
  expect_triangle(strip[3], 2, 5, 4, 5);
  const auto polygon = assemble(Primitive::kPolygon, {0, 1, 2, 3, 4});
  ASSERT_EQ(polygon.size(), 3u);
  expect_triangle(polygon[2], 0, 3, 4, 0);
}

// The flagged edges of the triangles, as (from, to) vertex pairs.
std::set<std::pair<std::uint32_t, std::uint32_t>> flagged_edges(
    const std::vector<AssembledTriangle>& triangles) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const AssembledTriangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t.edges & (1 << k)) edges.insert({t.v[k], t.v[(k + 1) % 3]});
    }
  }
  return edges;
}

TEST(PrimitiveAssembly, EdgeFlagsMarkTheOutlineOnly) {
  using Edges = std::set<std::pair<std::uint32_t, std::uint32_t>>;
  EXPECT_EQ(flagged_edges(assemble(Primitive::kQuads, {0, 1, 2, 3, 4, 5, 6, 7})),
            (Edges{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}}));
  // Quads 0 1 3 2 and 2 3 5 4: edge 2–3 belongs to both, once in each direction.
  EXPECT_EQ(flagged_edges(assemble(Primitive::kQuadStrip, {0, 1, 2, 3, 4, 5})),
            (Edges{{0, 1}, {1, 3}, {3, 2}, {2, 0}, {2, 3}, {3, 5}, {5, 4}, {4, 2}}));
  EXPECT_EQ(flagged_edges(assemble(Primitive::kPolygon, {0, 1, 2, 3, 4})),
            (Edges{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}}));
  EXPECT_EQ(flagged_edges(assemble(Primitive::kPolygon, {0, 1, 2})),
            (Edges{{0, 1}, {1, 2}, {2, 0}}));
  // Triangles of lists, strips and fans keep all three edges, as in GL.
  for (const AssembledTriangle& t : assemble(Primitive::kTriangleFan, {0, 1, 2, 3, 4}))
    EXPECT_EQ(t.edges, 0b111);
  for (const AssembledTriangle& t : assemble(Primitive::kTriangleStrip, {0, 1, 2, 3, 4}))
    EXPECT_EQ(t.edges, 0b111);
}

TEST(PrimitiveAssembly, RestartBeginsANewStrip) {
  const auto strip = assemble(Primitive::kTriangleStrip, {0, 1, 2, 99, 3, 4, 5}, 99u);
  ASSERT_EQ(strip.size(), 2u);
  expect_triangle(strip[1], 3, 4, 5, 5);
}

}  // namespace
}  // namespace facet::pipeline
