// Walking a polyline through a dash pattern.
#include "facet/raster/dash.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::raster {

std::vector<std::vector<glm::dvec2>> dash(std::span<const glm::dvec2> points, bool closed,
                                          std::span<const double> on_off, double offset) {
  if (on_off.empty() || on_off.size() % 2 != 0)
    throw_invalid_argument("dash pattern", str_cat(on_off.size(), " lengths"),
                           "needs an even, non-zero count of on/off lengths");
  double period = 0;
  for (double v : on_off) {
    if (!std::isfinite(v) || v < 0) throw_invalid_argument("dash length", v, "must be ≥ 0");
    period += v;
  }
  if (period <= 0) throw_invalid_argument("dash pattern", period, "must have a positive length");
  if (!std::isfinite(offset)) throw_invalid_argument("dash offset", offset, "must be finite");

  std::vector<glm::dvec2> p(points.begin(), points.end());
  if (closed && p.size() > 2) p.push_back(p.front());
  double total = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) total += glm::distance(p[i], p[i + 1]);
  // Bound the work: a dash pattern finer than the line is long leaves a solid line.
  if (total / period > 1e6) return {p};

  // Where in the pattern the line starts.
  std::size_t k = 0;
  double left = on_off[0];
  double start = std::fmod(offset, period);
  if (start < 0) start += period;
  while (start > 0) {
    if (start < left) {
      left -= start;
      break;
    }
    start -= left;
    k = (k + 1) % on_off.size();
    left = on_off[k];
  }

  std::vector<std::vector<glm::dvec2>> pieces;
  std::vector<glm::dvec2> current;
  if (k % 2 == 0 && !p.empty()) current.push_back(p.front());
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const glm::dvec2 a = p[i], b = p[i + 1];
    const double length = glm::distance(a, b);
    double done = 0;
    while (length - done > left) {
      done += left;
      const glm::dvec2 q = a + (b - a) * (done / length);
      if (k % 2 == 0) {
        current.push_back(q);
        pieces.push_back(std::move(current));
        current.clear();
      } else {
        current = {q};
      }
      k = (k + 1) % on_off.size();
      left = on_off[k];
    }
    left -= length - done;
    if (k % 2 == 0) current.push_back(b);
  }
  if (current.size() > 1) pieces.push_back(std::move(current));
  // A closed line that starts and ends inside a dash joins the two halves into one.
  if (closed && pieces.size() > 1 && pieces.front().front() == p.front() &&
      pieces.back().back() == p.back()) {
    std::vector<glm::dvec2>& last = pieces.back();
    last.insert(last.end(), pieces.front().begin() + 1, pieces.front().end());
    pieces.erase(pieces.begin());
  }
  return pieces;
}

}  // namespace facet::raster
