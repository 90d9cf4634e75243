// The midpoint line algorithm: at each step, evaluate the implicit line function
// F(x, y) = Δy·x − Δx·y + c at the midpoint between the two candidate pixels and take the one on
// the line's side. It is Bresenham's algorithm derived another way; the tie rule is the same
// (the smaller minor coordinate), and so is the pixel set.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <vector>

#include <glm/vec2.hpp>

#include "facet/core/trace.hpp"

namespace facet::raster {

template <typename Plot>
void midpoint_line(int x0, int y0, int x1, int y1, Plot&& plot, Trace* trace = nullptr) {
  // Work in the frame where the major axis is u and steps are +1 along u and ±1 along v.
  const std::int64_t dx = std::int64_t{x1} - x0, dy = std::int64_t{y1} - y0;
  const bool steep = std::abs(dy) > std::abs(dx);
  const std::int64_t du = std::abs(steep ? dy : dx), dv = std::abs(steep ? dx : dy);
  const int su = (steep ? dy : dx) >= 0 ? 1 : -1, sv = (steep ? dx : dy) >= 0 ? 1 : -1;
  // F(u, v) = 2·(dv·u − du·v) relative to the start; the midpoint of the next column is at
  // (u + 1, v + ½), so d = F(1, ½) = 2dv − du, doubled to stay in integers.
  std::int64_t d = 2 * dv - du;
  int x = x0, y = y0;
  trace_step(trace, "start", "d0 = F(midpoint) = 2*dminor - dmajor", {{"d0", double(d)}});
  for (std::int64_t k = 0; k <= du; ++k) {
    plot(x, y);
    if (k == du) break;
    // d > 0: the line passes above the midpoint, take the upper pixel. d = 0: a tie, resolved
    // towards the smaller minor coordinate.
    const bool up = d > 0 || (d == 0 && sv < 0);
    trace_step(trace, "k",
               up ? "midpoint below the line: step the minor axis"
                  : "midpoint above the line: keep the minor coordinate",
               {{"k", double(k)}, {"d", double(d)}, {"x", double(x)}, {"y", double(y)}});
    if (up) {
      (steep ? x : y) += sv;
      d -= 2 * du;
    }
    (steep ? y : x) += su;
    d += 2 * dv;
  }
}

std::vector<glm::ivec2> midpoint_line_pixels(int x0, int y0, int x1, int y1,
                                             Trace* trace = nullptr);

}  // namespace facet::raster
