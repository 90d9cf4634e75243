// Bresenham's line algorithm: integer arithmetic only, all eight octants, with fast paths for
// horizontal, vertical and diagonal lines.
//
// Tie rule: where the ideal line passes exactly midway between two candidate pixels, the one with
// the smaller minor coordinate is taken. The pixel set therefore depends only on the segment, not
// on its direction; pixels are plotted from (x0, y0) to (x1, y1).
#pragma once

#include <algorithm>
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

// The pixels of bresenham_line(x0, y0, x1, y1) that lie in [0, width) × [0, height), in the same
// order, without visiting the others: the first visible step is found from the closed form of
// the minor offset, m(k) = the nearest integer to k·Δminor/Δmajor (ties as above), and the
// decision parameter is started there. The cost is bounded by the canvas, not the coordinates.
template <typename Plot>
void bresenham_line_clipped(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1,
                            int width, int height, Plot&& plot) {
  const std::int64_t dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  const bool steep = dy > dx;
  const std::int64_t du = steep ? dy : dx, dv = steep ? dx : dy;
  const int su = (steep ? y1 >= y0 : x1 >= x0) ? 1 : -1;
  const int sv = (steep ? x1 >= x0 : y1 >= y0) ? 1 : -1;
  const std::int64_t u0 = steep ? y0 : x0, v0 = steep ? x0 : y0;
  const std::int64_t u_size = steep ? height : width, v_size = steep ? width : height;
  auto floor_div = [](std::int64_t a, std::int64_t b) {  // b > 0
    return a >= 0 ? a / b : -((-a + b - 1) / b);
  };
  // m(k): ceil(k·dv/du − ½) when v ascends (ties to the smaller offset), floor(k·dv/du + ½) when
  // it descends (ties to the larger offset, the smaller coordinate).
  auto m_of = [&](std::int64_t k) -> std::int64_t {
    if (du == 0) return 0;
    return sv > 0 ? -floor_div(du - 2 * k * dv, 2 * du) : floor_div(2 * k * dv + du, 2 * du);
  };
  // Steps whose major coordinate is on the canvas.
  std::int64_t k0 = 0, k1 = du;
  if (su > 0) {
    k0 = std::max(k0, -u0);
    k1 = std::min(k1, u_size - 1 - u0);
  } else {
    k0 = std::max(k0, u0 - (u_size - 1));
    k1 = std::min(k1, u0);
  }
  if (k0 > k1) return;
  // The minor coordinate v0 + sv·m(k) is monotone in k: narrow [k0, k1] by binary search.
  auto v_at = [&](std::int64_t k) { return v0 + sv * m_of(k); };
  auto inside_v = [&](std::int64_t k) { return v_at(k) >= 0 && v_at(k) < v_size; };
  auto before = [&](std::int64_t k) { return sv > 0 ? v_at(k) < 0 : v_at(k) >= v_size; };
  // First k in [k0, k1] that is not before the canvas.
  std::int64_t lo = k0, hi = k1 + 1;
  while (lo < hi) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (before(mid))
      lo = mid + 1;
    else
      hi = mid;
  }
  k0 = lo;
  if (k0 > k1 || !inside_v(k0)) return;
  // Last k in [k0, k1] still inside.
  lo = k0, hi = k1;
  while (lo < hi) {
    const std::int64_t mid = lo + (hi - lo + 1) / 2;
    if (inside_v(mid))
      lo = mid;
    else
      hi = mid - 1;
  }
  k1 = lo;
  std::int64_t m = m_of(k0);
  std::int64_t p = 2 * dv * (k0 + 1) - du - 2 * du * m;
  const bool step_on_tie = sv < 0;
  for (std::int64_t k = k0; k <= k1; ++k) {
    const std::int64_t u = u0 + su * k, v = v0 + sv * m;
    plot(static_cast<int>(steep ? v : u), static_cast<int>(steep ? u : v));
    if (p > 0 || (p == 0 && step_on_tie)) {
      ++m;
      p -= 2 * du;
    }
    p += 2 * dv;
  }
}

// The pixels of bresenham_line in plotting order.
std::vector<glm::ivec2> bresenham_line_pixels(int x0, int y0, int x1, int y1,
                                              Trace* trace = nullptr);

}  // namespace facet::raster
