// The colour-model panels of the default demo plate, as panel functions (painter.hpp).
#pragma once

#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace facet::demos {

// The HSV hexcone seen from above: hue is the angle (0° = red, to the right, counter-clockwise),
// saturation the distance from the centre, V = 1.
std::optional<glm::dvec3> hsv_wheel(glm::dvec2 uv, double pixel);

// The RGB cube in isometric view along (1, 1, 1): the faces R = 1, G = 1, B = 1 around the
// white corner, with the cube's edges drawn.
std::optional<glm::dvec3> rgb_cube(glm::dvec2 uv, double pixel);

// The CIE 1931 xy chromaticity diagram: the spectral locus filled with its colours (clipped to
// sRGB), the sRGB gamut triangle, the D65 white point, and axes with ticks every 0.1.
std::optional<glm::dvec3> chromaticity_diagram(glm::dvec2 uv, double pixel);

}  // namespace facet::demos
