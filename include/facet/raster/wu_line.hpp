// Xiaolin Wu's antialiased line: along the major axis, each step lights the two pixels that
// straddle the ideal line with intensities 1 − f and f, f the fractional part of the minor
// coordinate; the endpoints are weighted by how much of their pixel the segment covers. Pixel
// centres are at +½ (GL window coordinates).
#pragma once

#include <cmath>
#include <utility>

namespace facet::raster {

// Calls plot(x, y, coverage) with coverage in (0, 1].
template <typename Plot>
void wu_line(double x0, double y0, double x1, double y1, Plot&& plot) {
  const bool steep = std::abs(y1 - y0) > std::abs(x1 - x0);
  // Work with pixel-centre coordinates, major axis along u.
  double u0 = (steep ? y0 : x0) - 0.5, v0 = (steep ? x0 : y0) - 0.5;
  double u1 = (steep ? y1 : x1) - 0.5, v1 = (steep ? x1 : y1) - 0.5;
  if (u1 < u0) {
    std::swap(u0, u1);
    std::swap(v0, v1);
  }
  auto put = [&](long long u, long long v, double c) {
    if (c <= 0) return;
    if (steep)
      plot(static_cast<int>(v), static_cast<int>(u), std::min(c, 1.0));
    else
      plot(static_cast<int>(u), static_cast<int>(v), std::min(c, 1.0));
  };
  const double du = u1 - u0;
  const double gradient = du == 0 ? 0 : (v1 - v0) / du;
  // The segment covers u ∈ [u0, u1]; pixel column i (centre at i) gets the part of it within
  // [i − ½, i + ½).
  const long long first = std::llround(u0), last = std::llround(u1);
  for (long long i = first; i <= last; ++i) {
    const double centre = static_cast<double>(i);
    const double lo = std::max(u0, centre - 0.5), hi = std::min(u1, centre + 0.5);
    const double weight = first == last ? std::max(hi - lo, 0.0) + (du == 0 ? 1 : 0) : hi - lo;
    if (weight <= 0) continue;
    const double v = v0 + gradient * (0.5 * (lo + hi) - u0);
    const double base = std::floor(v), f = v - base;
    put(i, static_cast<long long>(base), weight * (1 - f));
    put(i, static_cast<long long>(base) + 1, weight * f);
  }
}

}  // namespace facet::raster
