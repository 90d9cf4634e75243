// Chaikin and the four-point scheme (subdivision_curves.hpp).
#include "facet/geom/subdivision_curves.hpp"

#include "facet/core/error.hpp"

namespace facet::geom {
namespace {

void check(std::span<const glm::dvec3> p, int rounds, bool closed) {
  if (p.size() < (closed ? 3u : 2u))
    throw Error(ErrorKind::kInvalidArgument, "subdivision: too few points");
  if (rounds < 0 || rounds > 16) throw_invalid_argument("rounds", rounds, "must be in [0, 16]");
}

}  // namespace

std::vector<glm::dvec3> chaikin(std::span<const glm::dvec3> input, int rounds, bool closed) {
  check(input, rounds, closed);
  std::vector<glm::dvec3> p(input.begin(), input.end());
  for (int r = 0; r < rounds; ++r) {
    std::vector<glm::dvec3> q;
    const std::size_t n = p.size(), edges = closed ? n : n - 1;
    if (!closed) q.push_back(p.front());
    for (std::size_t k = 0; k < edges; ++k) {
      const glm::dvec3 a = p[k], b = p[(k + 1) % n];
      q.push_back(0.75 * a + 0.25 * b);
      q.push_back(0.25 * a + 0.75 * b);
    }
    if (!closed) q.push_back(p.back());
    p = std::move(q);
  }
  return p;
}

std::vector<glm::dvec3> four_point(std::span<const glm::dvec3> input, int rounds, bool closed,
                                   double w) {
  check(input, rounds, closed);
  std::vector<glm::dvec3> p(input.begin(), input.end());
  for (int r = 0; r < rounds; ++r) {
    const auto n = static_cast<std::ptrdiff_t>(p.size());
    const auto at = [&](std::ptrdiff_t i) -> glm::dvec3 {
      if (closed) return p[static_cast<std::size_t>(((i % n) + n) % n)];
      // Open: reflect the missing neighbours through the end points.
      if (i < 0) return 2.0 * p.front() - p[static_cast<std::size_t>(-i)];
      if (i >= n) return 2.0 * p.back() - p[static_cast<std::size_t>(2 * (n - 1) - i)];
      return p[static_cast<std::size_t>(i)];
    };
    std::vector<glm::dvec3> q;
    const std::ptrdiff_t edges = closed ? n : n - 1;
    for (std::ptrdiff_t k = 0; k < edges; ++k) {
      q.push_back(at(k));
      q.push_back(-w * at(k - 1) + (0.5 + w) * at(k) + (0.5 + w) * at(k + 1) - w * at(k + 2));
    }
    if (!closed) q.push_back(p.back());
    p = std::move(q);
  }
  return p;
}

}  // namespace facet::geom
