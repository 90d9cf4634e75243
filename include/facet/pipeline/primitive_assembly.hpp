// Primitive assembly: from a stream of vertex indices to the points, line segments and triangles
// a draw describes — for triangles lists,
// strips and fans, and for the GL layer quads, quad strips and convex polygons — with GL's
// vertex orders (every other strip triangle swaps its first two vertices so all keep the strip's
// winding), its provoking vertices for flat shading, edge flags for the polygon modes, and
// primitive restart.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "facet/pipeline/render_state.hpp"

namespace facet::pipeline {

enum class Primitive {
  kPoints,
  kLines,
  kLineStrip,
  kLineLoop,
  kTriangles,
  kTriangleStrip,
  kTriangleFan,
  kQuads,
  kQuadStrip,
  kPolygon,
};

// Bit k of `edges` is the edge flag of the edge from v[k] to v[(k + 1) % 3]: set when the edge
// lies on the boundary of the primitive, so that polygon line and point modes draw the outline
// of a quad or polygon, not the diagonals it was split along (GL's edge flags).
struct AssembledTriangle {
  std::uint32_t v[3];
  std::uint8_t provoking = 2;  // which of v[] gives flat varyings
  std::uint8_t edges = 0b111;
};

struct AssembledLine {
  std::uint32_t v[2];
  std::uint8_t provoking = 1;
  // Whether the line starts a primitive (each of GL_LINES, the first of a strip or loop), where
  // GL's line stipple restarts its pattern.
  bool starts = true;
};

constexpr bool is_point_primitive(Primitive p) noexcept {
  return p == Primitive::kPoints;
}
constexpr bool is_line_primitive(Primitive p) noexcept {
  return p == Primitive::kLines || p == Primitive::kLineStrip || p == Primitive::kLineLoop;
}

// The segments of GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP (restart ends a strip or loop; a
// loop closes back to its first vertex).
void assemble_lines(Primitive primitive, std::span<const std::uint32_t> indices,
                    std::optional<std::uint32_t> restart, ProvokingVertex provoking,
                    std::vector<AssembledLine>& out);

// `indices` are positions in the vertex stream (0 … count − 1 when drawing without an index
// buffer). An index equal to `restart` ends the current strip, fan or polygon and starts anew.
//
// A quad is split along one of its diagonals (GL leaves which to the implementation). Through
// its last vertex (1–3) when some varying is flat, so that both halves hold the vertex flat
// shading takes; else through its first (0–2), as Mesa and GPUs split quads, so that smooth
// colours interpolate across a quad as they do there.
enum class QuadDiagonal { kThroughLast, kThroughFirst };

void assemble_triangles(Primitive primitive, std::span<const std::uint32_t> indices,
                        std::optional<std::uint32_t> restart, ProvokingVertex provoking,
                        QuadDiagonal diagonal, std::vector<AssembledTriangle>& out);

}  // namespace facet::pipeline
