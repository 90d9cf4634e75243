// B-splines and NURBS (bspline.hpp).
#include "facet/geom/bspline.hpp"

#include <algorithm>
#include <cmath>

#include <glm/vec4.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"

namespace facet::geom {
namespace {

[[noreturn]] void fail(const std::string& why) {
  throw Error(ErrorKind::kInvalidArgument, "b-spline: " + why);
}

// a / b with 0/0 = 0, as the recursion takes it.
double ratio(double a, double b) {
  return b == 0 ? 0 : a / b;
}

}  // namespace

void BSpline::validate() const {
  if (degree < 1 || degree > 32) fail(str_cat("degree ", degree, " is outside [1, 32]"));
  const std::size_t n = points.size();
  if (n < static_cast<std::size_t>(degree) + 1)
    fail(str_cat("degree ", degree, " needs at least ", degree + 1, " control points, not ", n));
  if (knots.size() != n + static_cast<std::size_t>(degree) + 1)
    fail(str_cat("needs ", n + static_cast<std::size_t>(degree) + 1,
                 " knots (points + degree + 1), not ", knots.size()));
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) fail(str_cat("knot ", i, " is not finite"));
    if (i > 0 && knots[i] < knots[i - 1]) fail(str_cat("knot ", i, " decreases"));
  }
  if (!(domain_end() > domain_start())) fail("the domain [t_p, t_n] is empty");
  if (!weights.empty()) {
    if (weights.size() != n) fail(str_cat("needs ", n, " weights, one per point"));
    for (std::size_t i = 0; i < n; ++i) {
      if (!(weights[i] > 0) || !std::isfinite(weights[i]))
        fail(str_cat("weight ", i, " must be positive"));
    }
  }
}

std::vector<double> uniform_knots(int n, int degree) {
  std::vector<double> t;
  for (int i = 0; i < n + degree + 1; ++i) t.push_back(i);
  return t;
}

std::vector<double> clamped_knots(int n, int degree) {
  if (n < degree + 1) fail(str_cat("degree ", degree, " needs at least ", degree + 1, " points"));
  std::vector<double> t(static_cast<std::size_t>(degree) + 1, 0.0);
  const int inner = n - degree - 1;
  for (int i = 1; i <= inner; ++i) t.push_back(static_cast<double>(i) / (inner + 1));
  t.insert(t.end(), static_cast<std::size_t>(degree) + 1, 1.0);
  return t;
}

int find_span(std::span<const double> knots, int degree, int n, double u) {
  const auto t = [&](int i) { return knots[static_cast<std::size_t>(i)]; };
  u = std::clamp(u, t(degree), t(n));
  if (u >= t(n)) {
    int span = n - 1;
    while (span > degree && t(span) == t(span + 1)) --span;  // the last non-empty span
    return span;
  }
  // The last i in [degree, n − 1] with t_i ≤ u.
  int lo = degree, hi = n;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    (u < t(mid) ? hi : lo) = mid;
  }
  return lo;
}

double cox_de_boor(std::span<const double> knots, int i, int degree, double u) {
  const auto t = [&](int k) { return knots[static_cast<std::size_t>(k)]; };
  if (degree == 0) {
    if (t(i) <= u && u < t(i + 1)) return 1;
    // The curve's end: the last non-empty span is closed.
    const int last = static_cast<int>(knots.size()) - 1;
    if (u == t(last) && t(i) < t(i + 1) && t(i + 1) == t(last)) return 1;
    return 0;
  }
  return ratio(u - t(i), t(i + degree) - t(i)) * cox_de_boor(knots, i, degree - 1, u) +
         ratio(t(i + degree + 1) - u, t(i + degree + 1) - t(i + 1)) *
             cox_de_boor(knots, i + 1, degree - 1, u);
}

std::vector<double> basis_functions(std::span<const double> knots, int degree, int span, double u,
                                    std::vector<std::vector<double>>* table) {
  const auto t = [&](int k) { return knots[static_cast<std::size_t>(k)]; };
  std::vector<double> n{1.0};  // N(span,0)
  if (table) *table = {n};
  for (int r = 1; r <= degree; ++r) {
    // Row r from row r − 1: N(span−r+j, r) for j = 0 … r.
    std::vector<double> next(static_cast<std::size_t>(r) + 1, 0.0);
    for (int j = 0; j <= r; ++j) {
      const int i = span - r + j;
      double v = 0;
      if (j > 0) v += ratio(u - t(i), t(i + r) - t(i)) * n[static_cast<std::size_t>(j) - 1];
      if (j < r)
        v += ratio(t(i + r + 1) - u, t(i + r + 1) - t(i + 1)) * n[static_cast<std::size_t>(j)];
      next[static_cast<std::size_t>(j)] = v;
    }
    n = std::move(next);
    if (table) table->push_back(n);
  }
  return n;
}

glm::dvec3 evaluate_bspline(const BSpline& c, double u) {
  c.validate();
  const int p = c.degree, n = static_cast<int>(c.points.size());
  const int span = find_span(c.knots, p, n, u);
  u = std::clamp(u, c.domain_start(), c.domain_end());
  const auto t = [&](int k) { return c.knots[static_cast<std::size_t>(k)]; };
  std::vector<glm::dvec4> d;
  for (int j = 0; j <= p; ++j) {
    const auto i = static_cast<std::size_t>(span - p + j);
    const double w = c.weights.empty() ? 1.0 : c.weights[i];
    d.emplace_back(c.points[i] * w, w);
  }
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      const int i = span - p + j;
      const double a = ratio(u - t(i), t(i + p + 1 - r) - t(i));
      d[static_cast<std::size_t>(j)] =
          (1 - a) * d[static_cast<std::size_t>(j) - 1] + a * d[static_cast<std::size_t>(j)];
    }
  }
  const glm::dvec4 h = d[static_cast<std::size_t>(p)];
  return glm::dvec3(h) / h.w;
}

BSpline insert_knot(const BSpline& c, double u) {
  c.validate();
  if (!(u >= c.domain_start() && u <= c.domain_end()))
    fail(str_cat("knot ", u, " is outside the domain"));
  const int p = c.degree, n = static_cast<int>(c.points.size());
  const int k = find_span(c.knots, p, n, u);
  const auto t = [&](int i) { return c.knots[static_cast<std::size_t>(i)]; };
  const auto homogeneous = [&](int i) {
    const double w = c.weights.empty() ? 1.0 : c.weights[static_cast<std::size_t>(i)];
    return glm::dvec4(c.points[static_cast<std::size_t>(i)] * w, w);
  };
  std::vector<glm::dvec4> q;
  for (int i = 0; i <= n; ++i) {
    if (i <= k - p) {
      q.push_back(homogeneous(i));
    } else if (i > k) {
      q.push_back(homogeneous(i - 1));
    } else {
      const double a = ratio(u - t(i), t(i + p) - t(i));
      q.push_back((1 - a) * homogeneous(i - 1) + a * homogeneous(i));
    }
  }
  BSpline out;
  out.degree = p;
  out.knots = c.knots;
  out.knots.insert(out.knots.begin() + k + 1, u);
  for (const glm::dvec4& h : q) {
    out.points.push_back(glm::dvec3(h) / h.w);
    if (!c.weights.empty()) out.weights.push_back(h.w);
  }
  return out;
}

std::vector<std::vector<glm::dvec4>> bezier_segments(const BSpline& curve) {
  curve.validate();
  const int p = curve.degree;
  BSpline c = curve;
  const auto multiplicity = [&](double u) {
    return static_cast<int>(std::count(c.knots.begin(), c.knots.end(), u));
  };
  std::vector<double> distinct;
  for (std::size_t i = static_cast<std::size_t>(p); i <= c.points.size(); ++i) {
    if (distinct.empty() || c.knots[i] != distinct.back()) distinct.push_back(c.knots[i]);
  }
  for (double u : distinct) {
    while (multiplicity(u) < p) c = insert_knot(c, u);
  }
  std::vector<std::vector<glm::dvec4>> segments;
  const std::size_t n = c.points.size();
  for (std::size_t i = static_cast<std::size_t>(p); i < n; ++i) {
    if (!(c.knots[i] < c.knots[i + 1])) continue;
    std::vector<glm::dvec4>& s = segments.emplace_back();
    for (std::size_t k = i - static_cast<std::size_t>(p); k <= i; ++k) {
      const double w = c.weights.empty() ? 1.0 : c.weights[k];
      s.emplace_back(c.points[k] * w, w);
    }
  }
  return segments;
}

std::vector<glm::dvec3> flatten_bspline(const BSpline& curve, double tolerance) {
  std::vector<glm::dvec3> out;
  for (const std::vector<glm::dvec4>& segment : bezier_segments(curve)) {
    const std::vector<glm::dvec3> part = flatten_rational_bezier(segment, tolerance);
    out.insert(out.end(), part.begin() + (out.empty() ? 0 : 1), part.end());
  }
  return out;
}

BSpline nurbs_circle(double radius) {
  BSpline c;
  c.degree = 2;
  c.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  const double r = radius, s = std::sqrt(0.5);
  c.points = {{r, 0, 0},   {r, r, 0},  {0, r, 0},  {-r, r, 0}, {-r, 0, 0},
              {-r, -r, 0}, {0, -r, 0}, {r, -r, 0}, {r, 0, 0}};
  c.weights = {1, s, 1, s, 1, s, 1, s, 1};
  return c;
}

}  // namespace facet::geom
