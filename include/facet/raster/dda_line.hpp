// The digital differential analyzer: step the major axis by one pixel and the other by the
// slope, rounding to the nearest pixel. Floating point, as in the texts, but a zero-length line
// plots its one pixel instead of dividing by zero.
#pragma once

#include <cmath>
#include <vector>

#include <glm/vec2.hpp>

#include "facet/core/trace.hpp"

namespace facet::raster {

template <typename Plot>
void dda_line(double x0, double y0, double x1, double y1, Plot&& plot, Trace* trace = nullptr) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double steps = std::max(std::abs(std::round(x1) - std::round(x0)),
                                std::abs(std::round(y1) - std::round(y0)));
  if (steps == 0) {
    trace_step(trace, "point", "zero length: one pixel");
    plot(static_cast<int>(std::round(x0)), static_cast<int>(std::round(y0)));
    return;
  }
  const double x_inc = dx / steps, y_inc = dy / steps;
  trace_step(trace, "increments", "steps = max(|dx|, |dy|), x_inc = dx / steps, y_inc = dy / steps",
             {{"steps", steps}, {"x_inc", x_inc}, {"y_inc", y_inc}});
  double x = x0, y = y0;
  for (int k = 0; k <= static_cast<int>(steps); ++k) {
    // Each point is computed from the start rather than accumulated, so no error builds up.
    x = x0 + k * x_inc;
    y = y0 + k * y_inc;
    trace_step(trace, "k", "plot (round(x), round(y))", {{"k", double(k)}, {"x", x}, {"y", y}});
    plot(static_cast<int>(std::round(x)), static_cast<int>(std::round(y)));
  }
}

std::vector<glm::ivec2> dda_line_pixels(double x0, double y0, double x1, double y1,
                                        Trace* trace = nullptr);

}  // namespace facet::raster
