// The device colour models of the texts: RGB, CMY, CMYK, HSV (hexcone), HLS (double hexcone) and
// YIQ. All take and return components in [0, 1] except hue, which is in degrees [0, 360).
//
// These models act on the stored (sRGB-encoded) RGB values, as the texts' algorithms do. Each
// function takes an optional Trace and then records its intermediate steps (max, min, Δ, sector…).
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/core/trace.hpp"

namespace facet {

// [c m y] = 1 − [r g b]: subtractive primaries, the complement of the additive ones.
glm::dvec3 rgb_to_cmy(const glm::dvec3& rgb, Trace* trace = nullptr);
glm::dvec3 cmy_to_rgb(const glm::dvec3& cmy, Trace* trace = nullptr);

// CMYK with full black generation (undercolour removal): K = min(C, M, Y), the others rescaled
// to 1 − K. Black is (0, 0, 0, 1).
glm::dvec4 rgb_to_cmyk(const glm::dvec3& rgb, Trace* trace = nullptr);
glm::dvec3 cmyk_to_rgb(const glm::dvec4& cmyk, Trace* trace = nullptr);

// Smith's hexcone: V = max, S = Δ/max, H from the sector of the largest component.
// Grey (Δ = 0) has an undefined hue, returned as 0. Result: (H°, S, V).
glm::dvec3 rgb_to_hsv(const glm::dvec3& rgb, Trace* trace = nullptr);
glm::dvec3 hsv_to_rgb(const glm::dvec3& hsv, Trace* trace = nullptr);

// The double hexcone: L = (max + min)/2, S = Δ/(max + min) for L ≤ ½ else Δ/(2 − max − min).
// Result: (H°, L, S), in the order of the model's name.
glm::dvec3 rgb_to_hls(const glm::dvec3& rgb, Trace* trace = nullptr);
glm::dvec3 hls_to_rgb(const glm::dvec3& hls, Trace* trace = nullptr);

// NTSC YIQ: Y is luma (0.299, 0.587, 0.114); I and Q carry chroma, signed.
glm::dvec3 rgb_to_yiq(const glm::dvec3& rgb, Trace* trace = nullptr);
glm::dvec3 yiq_to_rgb(const glm::dvec3& yiq, Trace* trace = nullptr);

}  // namespace facet
