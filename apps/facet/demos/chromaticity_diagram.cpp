// The CIE 1931 xy chromaticity diagram: each sample inside the spectral locus is coloured with
// its own chromaticity at full brightness (xyY → XYZ → linear sRGB, negative components clipped,
// scaled so the largest is 1), with the sRGB gamut and the D65 white point on top.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "demos/color_panels.hpp"
#include "demos/painter.hpp"
#include "facet/core/cie.hpp"
#include "facet/core/transfer.hpp"

namespace facet::demos {
namespace {

// The diagram shows x, y ∈ [kLow, kLow + kSpan].
constexpr double kLow = -0.06;
constexpr double kSpan = 0.92;

glm::dvec3 chromaticity_color(glm::dvec2 xy) {
  const glm::dvec3 xyz = xyY_to_xyz({xy.x, xy.y, 1.0});
  glm::dvec3 rgb = glm::max(xyz_to_linear_rgb(xyz), glm::dvec3(0.0));
  rgb /= std::max({rgb.r, rgb.g, rgb.b, 1e-12});
  return {srgb_encode(rgb.r), srgb_encode(rgb.g), srgb_encode(rgb.b)};
}

}  // namespace

std::optional<glm::dvec3> chromaticity_diagram(glm::dvec2 uv, double pixel) {
  const glm::dvec2 p = uv * kSpan + kLow;  // chromaticity coordinates
  const double px = pixel * kSpan;         // one pixel in chromaticity units

  const glm::dvec2 gamut[3] = {kSrgbRed, kSrgbGreen, kSrgbBlue};
  for (int i = 0; i < 3; ++i) {
    if (on_segment(p, gamut[i], gamut[(i + 1) % 3], 0.8 * px)) return glm::dvec3(0.05);
  }
  const double d = glm::length(p - glm::dvec2(kD65));
  if (d < 4.5 * px) return d > 2.5 * px ? glm::dvec3(0.05) : glm::dvec3(1.0);

  if (inside_spectral_locus(p)) return chromaticity_color(p);

  // Axes from 0 to 0.8 (x) and 0.9 (y), ticks every 0.1 pointing out of the plot.
  const glm::dvec3 axis(0.6);
  if (on_segment(p, {0, 0}, {0.8, 0}, 0.6 * px) || on_segment(p, {0, 0}, {0, 0.9}, 0.6 * px)) {
    return axis;
  }
  for (int k = 1; k <= 9; ++k) {
    const double t = 0.1 * k;
    if (k <= 8 && on_segment(p, {t, 0}, {t, -5 * px}, 0.6 * px)) return axis;
    if (on_segment(p, {0, t}, {-5 * px, t}, 0.6 * px)) return axis;
  }
  return std::nullopt;
}

}  // namespace facet::demos
