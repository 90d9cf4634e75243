// Bezier curves (bezier.hpp).
#include "facet/geom/bezier.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::geom {
namespace {

void require_points(std::span<const glm::dvec3> p, const char* what) {
  if (p.empty()) throw Error(ErrorKind::kInvalidArgument, str_cat(what, ": no control points"));
}

// Distance from x to the segment a–b.
double distance_to_segment(glm::dvec3 x, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(x - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(x - (a + t * ab));
}

glm::dvec3 projected(const glm::dvec4& h) {
  return glm::dvec3(h) / h.w;
}

// Recursive subdivision at ½ in homogeneous coordinates until the projected control polygon lies
// within `tolerance` of its chord.
void flatten_into(std::span<const glm::dvec4> h, double tolerance, int depth,
                  std::vector<glm::dvec3>& out) {
  const glm::dvec3 a = projected(h.front()), b = projected(h.back());
  double worst = 0;
  for (std::size_t k = 1; k + 1 < h.size(); ++k)
    worst = std::max(worst, distance_to_segment(projected(h[k]), a, b));
  if (worst <= tolerance || depth == 16) {
    out.push_back(b);
    return;
  }
  std::vector<glm::dvec4> row(h.begin(), h.end()), left, right(h.size());
  for (std::size_t r = 0; r < h.size(); ++r) {
    left.push_back(row.front());
    right[h.size() - 1 - r] = row[h.size() - 1 - r];
    for (std::size_t k = 0; k + 1 < row.size() - r; ++k) row[k] = 0.5 * (row[k] + row[k + 1]);
  }
  flatten_into(left, tolerance, depth + 1, out);
  flatten_into(right, tolerance, depth + 1, out);
}

}  // namespace

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  k = std::min(k, n - k);
  double c = 1;
  for (int j = 1; j <= k; ++j) c = c * (n - j + 1) / j;  // C(n,j) = (n − j + 1)/j · C(n,j−1)
  return std::round(c);
}

double bernstein(int n, int k, double u) {
  if (k < 0 || k > n) return 0;
  // Row by row of the recursion B(m,j) = (1 − u)·B(m−1,j) + u·B(m−1,j−1), from B(0,0) = 1.
  std::vector<double> row(static_cast<std::size_t>(n) + 1, 0.0);
  row[0] = 1;
  for (int m = 1; m <= n; ++m) {
    for (int j = m; j >= 0; --j) {
      const auto s = static_cast<std::size_t>(j);
      row[s] = (1 - u) * row[s] + (j > 0 ? u * row[s - 1] : 0.0);
    }
  }
  return row[static_cast<std::size_t>(k)];
}

glm::dvec3 bezier_point(std::span<const glm::dvec3> p, double u) {
  require_points(p, "bezier");
  const int n = static_cast<int>(p.size()) - 1;
  glm::dvec3 sum(0);
  for (int k = 0; k <= n; ++k)
    sum +=
        p[static_cast<std::size_t>(k)] * (binomial(n, k) * std::pow(u, k) * std::pow(1 - u, n - k));
  return sum;
}

std::vector<std::vector<glm::dvec3>> de_casteljau(std::span<const glm::dvec3> p, double u) {
  require_points(p, "de Casteljau");
  std::vector<std::vector<glm::dvec3>> rows{std::vector<glm::dvec3>(p.begin(), p.end())};
  while (rows.back().size() > 1) {
    const std::vector<glm::dvec3>& prev = rows.back();
    std::vector<glm::dvec3> next;
    for (std::size_t k = 0; k + 1 < prev.size(); ++k)
      next.push_back((1 - u) * prev[k] + u * prev[k + 1]);
    rows.push_back(std::move(next));
  }
  return rows;
}

glm::dvec3 de_casteljau_point(std::span<const glm::dvec3> p, double u) {
  return de_casteljau(p, u).back().front();
}

BezierSplit split_bezier(std::span<const glm::dvec3> p, double u) {
  const std::vector<std::vector<glm::dvec3>> rows = de_casteljau(p, u);
  BezierSplit s;
  for (const std::vector<glm::dvec3>& row : rows) s.left.push_back(row.front());
  for (auto row = rows.rbegin(); row != rows.rend(); ++row) s.right.push_back(row->back());
  return s;
}

std::vector<glm::dvec3> derivative_points(std::span<const glm::dvec3> p) {
  require_points(p, "bezier derivative");
  const double n = static_cast<double>(p.size() - 1);
  std::vector<glm::dvec3> d;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) d.push_back(n * (p[k + 1] - p[k]));
  return d;
}

glm::dvec3 bezier_tangent(std::span<const glm::dvec3> p, double u) {
  const std::vector<glm::dvec3> d = derivative_points(p);
  return d.empty() ? glm::dvec3(0) : de_casteljau_point(d, u);
}

std::vector<glm::dvec3> elevate_degree(std::span<const glm::dvec3> p) {
  require_points(p, "degree elevation");
  const std::size_t n = p.size() - 1;
  std::vector<glm::dvec3> q{p.front()};
  for (std::size_t k = 1; k <= n; ++k) {
    const double a = static_cast<double>(k) / static_cast<double>(n + 1);
    q.push_back(a * p[k - 1] + (1 - a) * p[k]);
  }
  q.push_back(p.back());
  return q;
}

std::vector<glm::dvec3> flatten_bezier(std::span<const glm::dvec3> p, double tolerance) {
  require_points(p, "bezier flattening");
  std::vector<glm::dvec4> h;
  for (const glm::dvec3& q : p) h.emplace_back(q, 1.0);
  return flatten_rational_bezier(h, tolerance);
}

std::vector<glm::dvec3> flatten_rational_bezier(std::span<const glm::dvec4> h, double tolerance) {
  if (h.empty()) throw Error(ErrorKind::kInvalidArgument, "bezier flattening: no control points");
  if (!(tolerance > 0)) throw_invalid_argument("tolerance", tolerance, "must be positive");
  for (const glm::dvec4& q : h) {
    if (!(q.w > 0)) throw_invalid_argument("weight", q.w, "must be positive");
  }
  std::vector<glm::dvec3> out{projected(h.front())};
  flatten_into(h, tolerance, 0, out);
  return out;
}

}  // namespace facet::geom
