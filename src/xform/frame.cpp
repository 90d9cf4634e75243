// Frames, combinations of points, and barycentric coordinates.
#include "facet/xform/frame.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/xform/inverse.hpp"

namespace facet::xform {

glm::dmat4 frame_to_world(const Frame& f) noexcept {
  return glm::dmat4(glm::dvec4(f.u, 0), glm::dvec4(f.v, 0), glm::dvec4(f.w, 0),
                    glm::dvec4(f.origin, 1));
}

glm::dmat4 world_to_frame(const Frame& f) {
  return affine_inverse(frame_to_world(f));
}

glm::dmat4 change_of_frame(const Frame& from, const Frame& to) {
  return world_to_frame(to) * frame_to_world(from);
}

glm::dvec3 affine_combination(std::span<const glm::dvec3> points, std::span<const double> weights) {
  if (points.empty() || points.size() != weights.size()) {
    throw Error(ErrorKind::kInvalidArgument, str_cat("affine combination: ", points.size(),
                                                     " points but ", weights.size(), " weights"));
  }
  double sum = 0;
  glm::dvec3 p(0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    sum += weights[i];
    p += weights[i] * points[i];
  }
  if (std::abs(sum - 1) > 1e-9) {
    throw_invalid_argument("sum of weights", sum,
                           "an affine combination of points needs weights that sum to 1");
  }
  return p;
}

glm::dvec3 convex_combination(std::span<const glm::dvec3> points, std::span<const double> weights) {
  for (double w : weights) {
    if (w < 0) throw_invalid_argument("weight", w, "a convex combination needs weights >= 0");
  }
  return affine_combination(points, weights);
}

glm::dvec3 barycentric(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  // Ratios of signed areas: α = area(p, b, c) / area(a, b, c), and so on.
  auto area2 = [](glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2) {
    return (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
  };
  const double total = area2(a, b, c);
  if (total == 0 || !std::isfinite(total)) {
    throw Error(ErrorKind::kInvalidArgument, "barycentric: the triangle is degenerate");
  }
  const double alpha = area2(p, b, c) / total;
  const double beta = area2(a, p, c) / total;
  return {alpha, beta, 1 - alpha - beta};
}

glm::dvec3 barycentric(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const glm::dvec3 e0 = b - a, e1 = c - a, ep = p - a;
  // Solve ep ≈ β·e0 + γ·e1 in the least-squares sense (the normal equations).
  const double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
  const double d20 = glm::dot(ep, e0), d21 = glm::dot(ep, e1);
  const double denom = d00 * d11 - d01 * d01;
  if (!(denom > 1e-300) || !std::isfinite(denom)) {
    throw Error(ErrorKind::kInvalidArgument, "barycentric: the triangle is degenerate");
  }
  const double beta = (d11 * d20 - d01 * d21) / denom;
  const double gamma = (d00 * d21 - d01 * d20) / denom;
  return {1 - beta - gamma, beta, gamma};
}

}  // namespace facet::xform
