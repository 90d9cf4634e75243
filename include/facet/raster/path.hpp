// Path — a shape made of closed contours, each a list of vertices (the last joins the first).
// Strokes, glyph outlines and rings with holes are paths; a single polygon is a path of one
// contour. The fill rule decides which regions are inside.
#pragma once

#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

namespace facet::raster {

using Contour = std::vector<glm::dvec2>;

struct Bounds {
  glm::dvec2 min, max;
  bool empty() const noexcept { return min.x > max.x || min.y > max.y; }
};

class Path {
 public:
  Path() = default;
  explicit Path(std::span<const glm::dvec2> polygon) { add(polygon); }

  // Starts a new contour at p; line_to extends it; close() ends it (closing is implicit).
  void move_to(glm::dvec2 p) { contours_.push_back({p}); }
  void line_to(glm::dvec2 p);
  void add(std::span<const glm::dvec2> contour) {
    contours_.emplace_back(contour.begin(), contour.end());
  }
  void append(const Path& other) {
    contours_.insert(contours_.end(), other.contours_.begin(), other.contours_.end());
  }

  const std::vector<Contour>& contours() const noexcept { return contours_; }
  bool empty() const noexcept { return contours_.empty(); }
  std::size_t vertex_count() const noexcept;
  Bounds bounds() const noexcept;  // empty bounds (min > max) for an empty path

  // Every vertex mapped by the affine 2D matrix m (homogeneous, column vectors).
  Path transformed(const glm::dmat3& m) const;
  // Throws kInvalidArgument naming the first non-finite vertex.
  void check_finite() const;

 private:
  std::vector<Contour> contours_;
};

}  // namespace facet::raster
