// Dashes for thick lines: a polyline cut into the pieces that a pattern of on/off lengths
// (in pixels along the line) leaves on. Each piece is stroked on its own, so caps apply to every
// dash, as in PostScript. The pattern runs on across vertices, and a closed polyline's last dash
// runs into its first.
#pragma once

#include <span>
#include <vector>

#include <glm/vec2.hpp>

namespace facet::raster {

// Throws kInvalidArgument for an odd count, a negative or non-finite length, or lengths summing
// to zero. `offset` shifts the pattern's start along the line.
std::vector<std::vector<glm::dvec2>> dash(std::span<const glm::dvec2> points, bool closed,
                                          std::span<const double> on_off, double offset = 0);

}  // namespace facet::raster
