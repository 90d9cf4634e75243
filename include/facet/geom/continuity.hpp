// Continuity where two Bezier curves meet (the first's end at the second's start): C⁰ (the
// points agree), C¹ (and the first derivatives), C² (and the second derivatives), and G¹ (the
// tangents point the same way, whatever their lengths). Derivatives from the end control points:
// P′(1) = n(p_n − p(n−1)), P″(1) = n(n−1)(p_n − 2p(n−1) + p(n−2)), and at the start of the next.
#pragma once

#include <span>

#include <glm/vec3.hpp>

namespace facet::geom {

struct JoinContinuity {
  bool c0 = false, c1 = false, c2 = false, g1 = false;
  glm::dvec3 gap{0};            // start of b − end of a
  glm::dvec3 d1_a{0}, d1_b{0};  // first derivatives each side
  glm::dvec3 d2_a{0}, d2_b{0};  // second derivatives each side
};

// Within `tolerance` (relative to the derivatives' sizes for C¹, C² and G¹).
JoinContinuity join_continuity(std::span<const glm::dvec3> a, std::span<const glm::dvec3> b,
                               double tolerance = 1e-9);

}  // namespace facet::geom
