// Cyrus–Beck line clipping against any convex polygon: for each edge with inward normal N and a
// point E on it, N·(P(t) − E) = 0 at t = N·(E − P0) / N·D; entering crossings raise t_E, leaving
// ones lower t_L, and the segment is visible for t ∈ [t_E, t_L].
#pragma once

#include <span>
#include <vector>

#include "facet/clip/clip_window.hpp"
#include "facet/core/trace.hpp"

namespace facet::clip {

// A convex clip polygon, either orientation, validated once.
class ConvexWindow {
 public:
  // Throws kInvalidArgument for fewer than 3 vertices, non-finite coordinates, zero area, or a
  // polygon that is not convex (naming the vertex where it turns the other way). Repeated and
  // collinear vertices are dropped.
  explicit ConvexWindow(std::span<const glm::dvec2> vertices);
  static ConvexWindow from(const ClipWindow& w);

  // Counter-clockwise, without repeated or collinear vertices.
  const std::vector<glm::dvec2>& vertices() const noexcept { return vertices_; }
  bool contains(glm::dvec2 p) const noexcept;

 private:
  std::vector<glm::dvec2> vertices_;
};

ClippedSegment cyrus_beck(glm::dvec2 p0, glm::dvec2 p1, const ConvexWindow& window,
                          Trace* trace = nullptr);
ClippedSegment cyrus_beck(glm::dvec2 p0, glm::dvec2 p1, const ClipWindow& w,
                          Trace* trace = nullptr);

}  // namespace facet::clip
