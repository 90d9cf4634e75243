// Continuity at a join (continuity.hpp).
#include "facet/geom/continuity.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::geom {
namespace {

bool close(glm::dvec3 x, glm::dvec3 y, double tolerance) {
  const double scale = std::max({1.0, glm::length(x), glm::length(y)});
  return glm::length(x - y) <= tolerance * scale;
}

}  // namespace

JoinContinuity join_continuity(std::span<const glm::dvec3> a, std::span<const glm::dvec3> b,
                               double tolerance) {
  if (a.size() < 2 || b.size() < 2)
    throw Error(ErrorKind::kInvalidArgument, "continuity: each curve needs two control points");
  const double n = static_cast<double>(a.size() - 1), m = static_cast<double>(b.size() - 1);
  const std::size_t e = a.size() - 1;
  JoinContinuity j;
  j.gap = b[0] - a[e];
  j.d1_a = n * (a[e] - a[e - 1]);
  j.d1_b = m * (b[1] - b[0]);
  if (a.size() > 2) j.d2_a = n * (n - 1) * (a[e] - 2.0 * a[e - 1] + a[e - 2]);
  if (b.size() > 2) j.d2_b = m * (m - 1) * (b[2] - 2.0 * b[1] + b[0]);
  j.c0 = close(a[e], b[0], tolerance);
  j.c1 = j.c0 && close(j.d1_a, j.d1_b, tolerance);
  j.c2 = j.c1 && close(j.d2_a, j.d2_b, tolerance);
  const double la = glm::length(j.d1_a), lb = glm::length(j.d1_b);
  j.g1 = j.c0 && la > 0 && lb > 0 && close(j.d1_a / la, j.d1_b / lb, tolerance);
  return j;
}

}  // namespace facet::geom
