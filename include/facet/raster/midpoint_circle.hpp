// Circles: the midpoint algorithm (integer decision variable p = 1 − r) and Bresenham's
// (d = 3 − 2r), both computing one octant and plotting the other seven by symmetry.
//
// The midpoint rule keeps the pixel whose row midpoint lies inside the circle; since x, y and r
// are integers, F(x + 1, y − ½) = x² + y² − y + ¼ − r² is never 0, so there are no ties.
// Bresenham's rule keeps the candidate with the smaller |x² + y² − r²|.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "facet/core/trace.hpp"

namespace facet::raster {

// Plots the up to eight distinct points (cx ± x, cy ± y) and (cx ± y, cy ± x).
template <typename Plot>
void plot_octants(int cx, int cy, int x, int y, Plot&& plot) {
  const int pts[8][2] = {{x, y}, {y, x}, {y, -x}, {x, -y}, {-x, -y}, {-y, -x}, {-y, x}, {-x, y}};
  for (int i = 0; i < 8; ++i) {
    bool seen = false;
    for (int j = 0; j < i && !seen; ++j) seen = pts[j][0] == pts[i][0] && pts[j][1] == pts[i][1];
    if (!seen) plot(cx + pts[i][0], cy + pts[i][1]);
  }
}

enum class CircleAlgorithm { kMidpoint, kBresenham };

// Calls plot(x, y) for every pixel of the circle of integer radius r ≥ 0 around (cx, cy); radius
// 0 is the centre pixel.
template <typename Plot>
void circle(CircleAlgorithm algorithm, int cx, int cy, int r, Plot&& plot, Trace* trace = nullptr) {
  std::int64_t x = 0, y = r;
  const bool midpoint = algorithm == CircleAlgorithm::kMidpoint;
  std::int64_t p = midpoint ? 1 - std::int64_t{r} : 3 - 2 * std::int64_t{r};
  trace_step(trace, "start", midpoint ? "p0 = 1 - r" : "d0 = 3 - 2r", {{"p0", double(p)}});
  while (x <= y) {
    plot_octants(cx, cy, int(x), int(y), plot);
    trace_step(trace, "k", "plot the eight symmetric points of (x, y)",
               {{"x", double(x)}, {"y", double(y)}, {"p", double(p)}});
    if (midpoint) {
      // The next column's midpoint (x + 1, y − ½): inside (p < 0) keeps y.
      if (p < 0) {
        p += 2 * (x + 1) + 1;
      } else {
        p += 2 * (x + 1) + 1 - 2 * (y - 1);
        --y;
      }
    } else {
      if (p < 0) {
        p += 4 * x + 6;
      } else {
        p += 4 * (x - y) + 10;
        --y;
      }
    }
    ++x;
  }
}

std::vector<glm::ivec2> circle_pixels(CircleAlgorithm algorithm, int cx, int cy, int r,
                                      Trace* trace = nullptr);

}  // namespace facet::raster
