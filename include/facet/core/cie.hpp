// CIE colorimetry: XYZ, xyY chromaticity and L*a*b*, and the spectral locus of the CIE 1931
// standard observer.
//
// RGB ↔ XYZ uses the sRGB primaries and the D65 white point. The matrix is derived from their
// chromaticities (the textbook construction) rather than typed in, and acts on linear RGB.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "facet/core/trace.hpp"

namespace facet {

// Chromaticities of the sRGB (Rec. 709) primaries and of the D65 white point.
inline constexpr glm::dvec2 kSrgbRed{0.64, 0.33};
inline constexpr glm::dvec2 kSrgbGreen{0.30, 0.60};
inline constexpr glm::dvec2 kSrgbBlue{0.15, 0.06};
inline constexpr glm::dvec2 kD65{0.3127, 0.3290};

// XYZ of a chromaticity at luminance Y.
glm::dvec3 xyY_to_xyz(const glm::dvec3& xyY, Trace* trace = nullptr);
// xyY of an XYZ colour; black (X+Y+Z = 0) gets the D65 chromaticity.
glm::dvec3 xyz_to_xyY(const glm::dvec3& xyz, Trace* trace = nullptr);

// The matrix taking linear RGB with the given primaries and white point (Y = 1) to XYZ:
// M = P · diag(P⁻¹ W), with P's columns the primaries' XYZ at Y = 1.
glm::dmat3 rgb_to_xyz_matrix(glm::dvec2 red, glm::dvec2 green, glm::dvec2 blue, glm::dvec2 white);
// The sRGB/D65 matrix and its inverse.
const glm::dmat3& srgb_to_xyz_matrix();
const glm::dmat3& xyz_to_srgb_matrix();

// The D65 white point in XYZ with Y = 1: (0.9505, 1, 1.0891).
glm::dvec3 d65_white_xyz();

glm::dvec3 linear_rgb_to_xyz(const glm::dvec3& rgb, Trace* trace = nullptr);
glm::dvec3 xyz_to_linear_rgb(const glm::dvec3& xyz, Trace* trace = nullptr);

// CIE 1976 L*a*b* relative to the D65 white (Y = 1 ↔ L* = 100).
glm::dvec3 xyz_to_lab(const glm::dvec3& xyz, Trace* trace = nullptr);
glm::dvec3 lab_to_xyz(const glm::dvec3& lab, Trace* trace = nullptr);

// The chromaticity (x, y) of monochromatic light of a wavelength in [380, 700] nm (clamped):
// the CIE 1931 2° observer's tabulated 5 nm values, interpolated linearly between them.
glm::dvec2 spectral_locus(double wavelength_nm) noexcept;
inline constexpr double kSpectralLocusFirstNm = 380;
inline constexpr double kSpectralLocusLastNm = 700;

// Whether a chromaticity lies inside the spectral locus closed by the line of purples (the
// colours of real light), by the crossing-number test.
bool inside_spectral_locus(glm::dvec2 xy) noexcept;

}  // namespace facet
