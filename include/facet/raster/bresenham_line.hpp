// Bresenham's line algorithm: integer arithmetic only, all eight octants, with fast paths for
// horizontal, vertical and diagonal lines.
//
// Tie rule: where the ideal line passes exactly midway between two candidate pixels, the one with
// the smaller minor coordinate is taken. The pixel set therefore depends only on the segment, not
// on its direction; pixels are plotted from (x0, y0) to (x1, y1).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "facet/core/trace.hpp"

namespace facet::raster {

// Calls plot(x, y) for every pixel of the segment, |Δx| + 1 or |Δy| + 1 of them.
template <typename Plot>
void bresenham_line(int x0, int y0, int x1, int y1, Plot&& plot, Trace* trace = nullptr) {
  const std::int64_t dx = std::abs(std::int64_t{x1} - x0), dy = std::abs(std::int64_t{y1} - y0);
  const int sx = x1 >= x0 ? 1 : -1, sy = y1 >= y0 ? 1 : -1;
  if (dy == 0 || dx == 0 || dx == dy) {
    // Horizontal, vertical, diagonal: no decisions to make.
    const std::int64_t n = std::max(dx, dy);
    const int stepx = dx == 0 ? 0 : sx, stepy = dy == 0 ? 0 : sy;
    trace_step(trace, "fast path",
               dy == 0   ? "horizontal"
               : dx == 0 ? "vertical"
                         : "diagonal",
               {{"n", double(n + 1)}});
    for (std::int64_t k = 0; k <= n; ++k) plot(x0 + int(k) * stepx, y0 + int(k) * stepy);
    return;
  }
  // Walk the major axis; p is the decision parameter 2·Δminor·k − 2·Δmajor·m + (2Δminor − Δmajor).
  const bool steep = dy > dx;
  const std::int64_t major = steep ? dy : dx, minor = steep ? dx : dy;
  const int minor_step = steep ? sx : sy;
  // Ties (p = 0) step the minor coordinate only when it is decreasing, so the smaller one wins.
  const bool step_on_tie = minor_step < 0;
  std::int64_t p = 2 * minor - major;
  int x = x0, y = y0;
  trace_step(trace, "start", "p0 = 2*dminor - dmajor",
             {{"dmajor", double(major)}, {"dminor", double(minor)}, {"p0", double(p)}});
  for (std::int64_t k = 0; k <= major; ++k) {
    plot(x, y);
    if (k == major) break;
    const bool step = p > 0 || (p == 0 && step_on_tie);
    trace_step(trace, "k",
               step ? "step both axes, p += 2*dminor - 2*dmajor"
                    : "step the major axis only, p += 2*dminor",
               {{"k", double(k)}, {"p", double(p)}, {"x", double(x)}, {"y", double(y)}});
    if (step) {
      (steep ? x : y) += minor_step;
      p -= 2 * major;
    }
    (steep ? y : x) += steep ? sy : sx;
    p += 2 * minor;
  }
}

// The pixels of bresenham_line in plotting order.
std::vector<glm::ivec2> bresenham_line_pixels(int x0, int y0, int x1, int y1,
                                              Trace* trace = nullptr);

}  // namespace facet::raster
