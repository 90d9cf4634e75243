// The stroker: offset sides, joins and caps of a polyline.
#include "facet/raster/stroke.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "facet/core/cross.hpp"
#include "facet/core/error.hpp"

namespace facet::raster {
namespace {

glm::dvec2 left_of(glm::dvec2 d) {
  return {-d.y, d.x};
}
class Stroker {
 public:
  explicit Stroker(const StrokeStyle& style) : style_(style), half_(0.5 * style.width) {}

  // The join at vertex p between directions d_in and d_out, walking on the left of the path.
  // Where the path doubles back on itself, both sides see the same turn; only the forward walk
  // draws the join there, or its outline would lie on itself twice.
  void join(Contour& out, glm::dvec2 p, glm::dvec2 d_in, glm::dvec2 d_out, bool forward) const {
    const glm::dvec2 n_in = left_of(d_in), n_out = left_of(d_out);
    const double turn = cross(d_in, d_out), along = glm::dot(d_in, d_out);
    out.push_back(p + half_ * n_in);
    const bool reversal = turn == 0 && along < 0;
    if (turn > 0 || (turn == 0 && along > 0) || (reversal && !forward)) {
      // A left turn puts this side inside the bend (or the path goes straight on).
      if (turn != 0 || reversal) out.push_back(p);
      out.push_back(p + half_ * n_out);
      return;
    }
    switch (style_.join) {
      case LineJoin::kMiter: {
        // The offset lines meet at p + (n_in + n_out)·h/(1 + n_in·n_out); the miter's length
        // over the line width is 1/cos(φ/2), φ the angle between the normals.
        const double cos_half = std::sqrt(std::max(0.0, 0.5 * (1 + glm::dot(n_in, n_out))));
        if (cos_half > 0 && 1 / cos_half <= style_.miter_limit) {
          out.push_back(p + (n_in + n_out) * (half_ / (1 + glm::dot(n_in, n_out))));
        }
        break;
      }
      case LineJoin::kRound: {
        // A right turn: clockwise from n_in to n_out.
        const double a0 = std::atan2(n_in.y, n_in.x);
        const double sweep = std::acos(std::clamp(glm::dot(n_in, n_out), -1.0, 1.0));
        append_arc(out, p, half_, a0, a0 - sweep, style_.tolerance);
        break;
      }
      case LineJoin::kBevel:
        break;
    }
    out.push_back(p + half_ * n_out);
  }

  // The cap at end point p, leaving in direction d: from p + h·left(d) round to p − h·left(d).
  void cap(Contour& out, glm::dvec2 p, glm::dvec2 d) const {
    const glm::dvec2 n = left_of(d);
    out.push_back(p + half_ * n);
    switch (style_.cap) {
      case LineCap::kButt:
        break;
      case LineCap::kSquare:
        out.push_back(p + half_ * (n + d));
        out.push_back(p + half_ * (d - n));
        break;
      case LineCap::kRound: {
        const double a0 = std::atan2(n.y, n.x);
        append_arc(out, p, half_, a0, a0 - std::numbers::pi, style_.tolerance);
        break;
      }
    }
    out.push_back(p - half_ * n);
  }

  // The dot that a lone point draws.
  Path dot(glm::dvec2 p) const {
    Path path;
    Contour c;
    if (style_.cap == LineCap::kRound) {
      append_arc(c, p, half_, 0, 2 * std::numbers::pi, style_.tolerance);
      c.pop_back();
    } else if (style_.cap == LineCap::kSquare) {
      c = {p + glm::dvec2(-half_, -half_), p + glm::dvec2(half_, -half_),
           p + glm::dvec2(half_, half_), p + glm::dvec2(-half_, half_)};
    }
    if (!c.empty()) path.add(c);
    return path;
  }

  Path open(const std::vector<glm::dvec2>& p) const {
    std::vector<glm::dvec2> d(p.size() - 1);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) d[i] = glm::normalize(p[i + 1] - p[i]);
    Contour out;
    out.push_back(p.front() + half_ * left_of(d.front()));
    for (std::size_t i = 1; i + 1 < p.size(); ++i) join(out, p[i], d[i - 1], d[i], true);
    cap(out, p.back(), d.back());
    for (std::size_t i = p.size() - 2; i >= 1; --i) join(out, p[i], -d[i], -d[i - 1], false);
    cap(out, p.front(), -d.front());
    Path path;
    path.add(out);
    return path;
  }

  Path closed(const std::vector<glm::dvec2>& p) const {
    const std::size_t n = p.size();
    std::vector<glm::dvec2> d(n);
    for (std::size_t i = 0; i < n; ++i) d[i] = glm::normalize(p[(i + 1) % n] - p[i]);
    Contour forward, backward;
    for (std::size_t i = 0; i < n; ++i) join(forward, p[i], d[(i + n - 1) % n], d[i], true);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = n - 1 - k;
      join(backward, p[i], -d[i], -d[(i + n - 1) % n], false);
    }
    Path path;
    path.add(forward);
    path.add(backward);
    return path;
  }

 private:
  StrokeStyle style_;
  double half_;
};

}  // namespace

void append_arc(Contour& out, glm::dvec2 c, double r, double a0, double a1, double tolerance) {
  // A chord of angle s is off the arc by r(1 − cos(s/2)); choose s so that it is ≤ tolerance.
  const double t = std::clamp(tolerance / std::max(r, 1e-9), 1e-6, 1.0);
  const double step = 2 * std::acos(1 - t);
  const int n = std::clamp(static_cast<int>(std::ceil(std::abs(a1 - a0) / step)), 1, 4096);
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    out.push_back(c + r * glm::dvec2(std::cos(a), std::sin(a)));
  }
}

Path stroke(std::span<const glm::dvec2> points, bool closed, const StrokeStyle& style) {
  if (!std::isfinite(style.width) || style.width <= 0)
    throw_invalid_argument("line width", style.width, "must be positive and finite");
  if (!std::isfinite(style.miter_limit) || style.miter_limit < 1)
    throw_invalid_argument("miter limit", style.miter_limit, "must be at least 1");
  if (!std::isfinite(style.tolerance) || style.tolerance <= 0)
    throw_invalid_argument("stroke tolerance", style.tolerance, "must be positive");
  std::vector<glm::dvec2> p;
  for (glm::dvec2 v : points) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      throw_invalid_argument("stroke point", str_cat("(", v.x, ", ", v.y, ")"), "must be finite");
    if (p.empty() || v != p.back()) p.push_back(v);
  }
  if (closed) {
    while (p.size() > 1 && p.back() == p.front()) p.pop_back();
  }
  const Stroker stroker(style);
  if (p.empty()) return {};
  if (p.size() == 1) return stroker.dot(p.front());
  if (closed && p.size() >= 3) return stroker.closed(p);
  return stroker.open(p);
}

}  // namespace facet::raster
