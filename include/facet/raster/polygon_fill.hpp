// Scan-line polygon fill with an edge table and an active edge list, under the even-odd or the
// non-zero winding rule, and the two inside tests as point queries.
//
// Pixel (x, y) is filled when its centre (x + ½, y + ½) is inside. An edge is active on scan
// line yc = y + ½ when ymin ≤ yc < ymax: this half-open rule counts a vertex shared by two edges
// once where the outline passes through it and twice or not at all at a local extreme, and it
// drops horizontal edges — the vertex problem of the texts. The same rule applied to x makes
// polygons that share an edge cover each pixel exactly once.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "facet/core/trace.hpp"
#include "facet/raster/path.hpp"

namespace facet::raster {

enum class FillRule { kEvenOdd, kNonZero };

// One span of filled pixels on row y: x in [x_begin, x_end).
struct Span {
  int y, x_begin, x_end;
};

// Fills the polygon's pixels inside [0, width) × [0, height), calling span() for each run,
// rows bottom to top. The work is bounded by the canvas, whatever the coordinates. Throws
// kInvalidArgument for fewer than 3 vertices or non-finite coordinates. Convex polygons take a
// fast path with the same result.
void fill_polygon(std::span<const glm::dvec2> polygon, FillRule rule, int width, int height,
                  const std::function<void(const Span&)>& span, Trace* trace = nullptr);
// The same for a path of several contours (holes, glyphs, strokes); contours with fewer than
// three vertices enclose nothing and are skipped.
void fill_path(const Path& path, FillRule rule, int width, int height,
               const std::function<void(const Span&)>& span, Trace* trace = nullptr);
// The same, one call per row with all of its spans, left to right (far fewer calls for shapes
// that cross a row many times).
using RowSpans = std::function<void(int y, std::span<const Span> spans)>;
void fill_path_rows(const Path& path, FillRule rule, int width, int height,
                    const RowSpans& row_spans, Trace* trace = nullptr);
std::vector<Span> polygon_spans(std::span<const glm::dvec2> polygon, FillRule rule, int width,
                                int height, Trace* trace = nullptr);

// The point queries: how many edges a ray from p to +x crosses (odd = inside under even-odd),
// and the winding number (non-zero = inside under the non-zero rule), with the same half-open
// rule for vertices.
int crossing_count(std::span<const glm::dvec2> polygon, glm::dvec2 p) noexcept;
int winding_number(std::span<const glm::dvec2> polygon, glm::dvec2 p) noexcept;
bool inside(std::span<const glm::dvec2> polygon, glm::dvec2 p, FillRule rule) noexcept;

}  // namespace facet::raster
