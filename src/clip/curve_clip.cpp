// Ellipse and circle clipping by crossing parameters and midpoint tests.
#include "facet/clip/curve_clip.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "facet/core/error.hpp"

namespace facet::clip {

std::vector<ArcInterval> clip_ellipse(glm::dvec2 c, double rx, double ry, const ClipWindow& w) {
  for (double v : {c.x, c.y, rx, ry}) {
    if (!std::isfinite(v)) throw_invalid_argument("ellipse", v, "parameters must be finite");
  }
  if (!(rx > 0) || !(ry > 0)) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("ellipse radii ", rx, ", ", ry, ": must be positive"));
  }
  constexpr double kTwoPi = 2 * std::numbers::pi;
  auto point = [&](double t) { return c + glm::dvec2(rx * std::cos(t), ry * std::sin(t)); };
  // Parameters where x = c.x + rx cos t meets x = xmin, xmax, and likewise y.
  std::vector<double> ts;
  auto add = [&](double cosine_or_sine, bool is_x) {
    if (cosine_or_sine < -1 || cosine_or_sine > 1) return;
    const double a = is_x ? std::acos(cosine_or_sine) : std::asin(cosine_or_sine);
    const double b = is_x ? kTwoPi - a : std::numbers::pi - a;
    for (double t : {a, b}) ts.push_back(std::fmod(t + kTwoPi, kTwoPi));
  };
  add((w.xmin - c.x) / rx, true);
  add((w.xmax - c.x) / rx, true);
  add((w.ymin - c.y) / ry, false);
  add((w.ymax - c.y) / ry, false);
  std::ranges::sort(ts);
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  if (ts.empty()) {
    if (w.contains(point(0))) return {{0, kTwoPi}};
    return {};
  }
  // Between consecutive crossings the curve is wholly in or out: test the middle.
  std::vector<ArcInterval> arcs;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double t0 = ts[i], t1 = i + 1 < ts.size() ? ts[i + 1] : ts[0] + kTwoPi;
    if (t1 - t0 <= 0 || !w.contains(point((t0 + t1) / 2))) continue;
    if (!arcs.empty() && arcs.back().t1 == t0) {
      arcs.back().t1 = t1;  // an arc only touching a boundary continues
    } else {
      arcs.push_back({t0, t1});
    }
  }
  // Join the last arc with the first across t = 0.
  if (arcs.size() > 1 && arcs.back().t1 == arcs.front().t0 + kTwoPi) {
    arcs.front() = {arcs.back().t0, arcs.front().t1 + kTwoPi};
    arcs.pop_back();
  }
  if (arcs.size() == 1 && arcs[0].t1 - arcs[0].t0 >= kTwoPi) return {{0, kTwoPi}};
  return arcs;
}

std::vector<ArcInterval> clip_circle(glm::dvec2 centre, double radius, const ClipWindow& w) {
  return clip_ellipse(centre, radius, radius, w);
}

}  // namespace facet::clip
