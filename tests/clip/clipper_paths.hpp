// Clipper (libpolyclipping), the oracle of the polygon clippers' tests, works on integers: a
// polygon's coordinates are scaled by 2^20 and rounded, so its vertices lie within 2^-21 of ours
// and areas agree to about 1e-5 of a unit square for polygons of size 10.
#pragma once

#include <cmath>
#include <span>

#include <glm/vec2.hpp>
#include <polyclipping/clipper.hpp>

namespace facet::clip::oracle {

inline constexpr double kScale = 1 << 20;

inline ClipperLib::Path to_path(std::span<const glm::dvec2> polygon) {
  ClipperLib::Path path;
  for (glm::dvec2 v : polygon) {
    path.push_back({static_cast<ClipperLib::cInt>(std::llround(v.x * kScale)),
                    static_cast<ClipperLib::cInt>(std::llround(v.y * kScale))});
  }
  return path;
}

}  // namespace facet::clip::oracle
