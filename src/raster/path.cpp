// Path construction, bounds and transformation.
#include "facet/raster/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>

#include "facet/core/error.hpp"

namespace facet::raster {

void Path::line_to(glm::dvec2 p) {
  if (contours_.empty()) contours_.emplace_back();
  contours_.back().push_back(p);
}

std::size_t Path::vertex_count() const noexcept {
  std::size_t n = 0;
  for (const Contour& c : contours_) n += c.size();
  return n;
}

Bounds Path::bounds() const noexcept {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Bounds b{{kInf, kInf}, {-kInf, -kInf}};
  for (const Contour& c : contours_) {
    for (glm::dvec2 v : c) {
      b.min = glm::min(b.min, v);
      b.max = glm::max(b.max, v);
    }
  }
  return b;
}

Path Path::transformed(const glm::dmat3& m) const {
  Path out;
  out.contours_.reserve(contours_.size());
  for (const Contour& c : contours_) {
    Contour& d = out.contours_.emplace_back();
    d.reserve(c.size());
    for (glm::dvec2 v : c) d.push_back(glm::dvec2(m * glm::dvec3(v, 1.0)));
  }
  return out;
}

void Path::check_finite() const {
  for (const Contour& c : contours_) {
    for (glm::dvec2 v : c) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
        throw_invalid_argument("path vertex", str_cat("(", v.x, ", ", v.y, ")"), "must be finite");
      }
    }
  }
}

}  // namespace facet::raster
