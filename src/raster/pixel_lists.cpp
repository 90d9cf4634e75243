// Pixel lists of the line, circle and ellipse algorithms, for traces and tests. Sizes are
// bounded so that a request cannot make a list of billions of pixels.
#include <cmath>

#include "facet/core/error.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/dda_line.hpp"
#include "facet/raster/midpoint_circle.hpp"
#include "facet/raster/midpoint_ellipse.hpp"
#include "facet/raster/midpoint_line.hpp"

namespace facet::raster {
namespace {

constexpr double kMaxExtent = 1 << 20;  // the longest line or largest radius listed

void check_extent(double v, const char* what) {
  if (!std::isfinite(v) || std::abs(v) > kMaxExtent) {
    throw_invalid_argument(what, v, str_cat("must be finite and at most ", kMaxExtent, " in size"));
  }
}

void check_line(double x0, double y0, double x1, double y1) {
  for (double v : {x0, y0, x1, y1}) check_extent(v, "line coordinate");
}

// Runs a pixel-plotting algorithm and collects what it plots, in order.
template <typename Draw>
std::vector<glm::ivec2> collect(Draw draw) {
  std::vector<glm::ivec2> out;
  draw([&](int x, int y) { out.push_back({x, y}); });
  return out;
}

}  // namespace

std::vector<glm::ivec2> bresenham_line_pixels(int x0, int y0, int x1, int y1, Trace* trace) {
  check_line(x0, y0, x1, y1);
  return collect([&](auto plot) { bresenham_line(x0, y0, x1, y1, plot, trace); });
}

std::vector<glm::ivec2> midpoint_line_pixels(int x0, int y0, int x1, int y1, Trace* trace) {
  check_line(x0, y0, x1, y1);
  return collect([&](auto plot) { midpoint_line(x0, y0, x1, y1, plot, trace); });
}

std::vector<glm::ivec2> dda_line_pixels(double x0, double y0, double x1, double y1, Trace* trace) {
  check_line(x0, y0, x1, y1);
  return collect([&](auto plot) { dda_line(x0, y0, x1, y1, plot, trace); });
}

std::vector<glm::ivec2> circle_pixels(CircleAlgorithm algorithm, int cx, int cy, int r,
                                      Trace* trace) {
  check_line(cx, cy, cx, cy);
  if (r < 0) throw_invalid_argument("radius", r, "must not be negative");
  check_extent(r, "radius");
  return collect([&](auto plot) { circle(algorithm, cx, cy, r, plot, trace); });
}

std::vector<glm::ivec2> ellipse_pixels(int cx, int cy, int rx, int ry, Trace* trace) {
  check_line(cx, cy, cx, cy);
  if (rx < 0 || ry < 0)
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("ellipse radii ", rx, ", ", ry, ": must not be negative"));
  check_extent(rx, "rx");
  check_extent(ry, "ry");
  return collect([&](auto plot) { midpoint_ellipse(cx, cy, rx, ry, plot, trace); });
}

}  // namespace facet::raster
