// The CLI takes angles in degrees, the library in radians: an angle in degrees times kDegree is
// the same angle in radians.
#pragma once

#include <numbers>

namespace facet::cli {

inline constexpr double kDegree = std::numbers::pi / 180;

}  // namespace facet::cli
