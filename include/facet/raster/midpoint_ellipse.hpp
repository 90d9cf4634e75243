// The midpoint ellipse algorithm for an axis-aligned ellipse with integer radii: region 1, where
// the slope is shallower than −1, steps x and decides y at the midpoint (x + 1, y − ½); region 2
// steps y and decides x at (x + ½, y − 1). The other three quadrants follow by symmetry. All
// decision values are kept multiplied by 4 so they stay integers.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "facet/core/trace.hpp"

namespace facet::raster {

// Plots the up to four distinct points (cx ± x, cy ± y).
template <typename Plot>
void plot_quadrants(int cx, int cy, int x, int y, Plot&& plot) {
  plot(cx + x, cy + y);
  if (x != 0) plot(cx - x, cy + y);
  if (y != 0) plot(cx + x, cy - y);
  if (x != 0 && y != 0) plot(cx - x, cy - y);
}

template <typename Plot>
void midpoint_ellipse(int cx, int cy, int rx, int ry, Plot&& plot, Trace* trace = nullptr) {
  if (ry == 0) {
    // Flat: the major axis as a line of pixels (region 1 would never start).
    for (int x = -rx; x <= rx; ++x) plot(cx + x, cy);
    return;
  }
  const std::int64_t a2 = std::int64_t{rx} * rx, b2 = std::int64_t{ry} * ry;
  std::int64_t x = 0, y = ry;
  // 4·p1 = 4·(b² − a²·b + a²/4)
  std::int64_t p = 4 * b2 - 4 * a2 * ry + a2;
  std::int64_t px = 0, py = 2 * a2 * y;  // the gradient terms 2b²x and 2a²y
  trace_step(trace, "region 1", "4*p1 = 4*ry^2 - 4*rx^2*ry + rx^2", {{"p1", double(p)}});
  while (px < py) {
    plot_quadrants(cx, cy, int(x), int(y), plot);
    trace_step(trace, "k", "region 1: step x",
               {{"x", double(x)}, {"y", double(y)}, {"p1", double(p)}});
    ++x;
    px += 2 * b2;
    if (p < 0) {
      p += 4 * (b2 + px);
    } else {
      --y;
      py -= 2 * a2;
      p += 4 * (b2 + px - py);
    }
  }
  // 4·p2 = 4·(b²(x + ½)² + a²(y − 1)² − a²b²)
  p = b2 * (4 * x * x + 4 * x + 1) + 4 * a2 * (y - 1) * (y - 1) - 4 * a2 * b2;
  trace_step(trace, "region 2", "4*p2 = ry^2 (2x + 1)^2 + 4 rx^2 (y - 1)^2 - 4 rx^2 ry^2",
             {{"p2", double(p)}});
  while (y >= 0) {
    plot_quadrants(cx, cy, int(x), int(y), plot);
    trace_step(trace, "k", "region 2: step y",
               {{"x", double(x)}, {"y", double(y)}, {"p2", double(p)}});
    if (y == 0) {
      // Very flat ellipses reach y = 0 before x = rx; the rest of the run lies on the axis.
      while (x < rx) plot_quadrants(cx, cy, int(++x), 0, plot);
      break;
    }
    --y;
    py -= 2 * a2;
    if (p > 0) {
      p += 4 * (a2 - py);
    } else {
      ++x;
      px += 2 * b2;
      p += 4 * (a2 - py + px);
    }
  }
}

std::vector<glm::ivec2> ellipse_pixels(int cx, int cy, int rx, int ry, Trace* trace = nullptr);

}  // namespace facet::raster
