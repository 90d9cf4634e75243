// Curves as the limit of refining a polygon:
//
//   - Chaikin's corner cutting: each edge p_k p(k+1) gives ¾p_k + ¼p(k+1) and ¼p_k + ¾p(k+1);
//     the limit is the uniform quadratic B-spline of the polygon.
//   - The four-point scheme (Dyn, Levin, Gregory): the old points stay, and each edge gets
//     (−w)p(k−1) + (½ + w)p_k + (½ + w)p(k+1) − w·p(k+2), w = 1/16 by default; the limit
//     interpolates the polygon and is C¹ for 0 < w < 1/8.
//
// Open polygons keep their end points (Chaikin) or reflect the missing neighbour (four-point);
// closed ones wrap around.
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace facet::geom {

std::vector<glm::dvec3> chaikin(std::span<const glm::dvec3> p, int rounds, bool closed = false);
std::vector<glm::dvec3> four_point(std::span<const glm::dvec3> p, int rounds, bool closed = false,
                                   double w = 1.0 / 16);

}  // namespace facet::geom
