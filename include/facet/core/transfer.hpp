// Transfer functions between linear light and stored values: the sRGB curve and plain gamma.
//
// Frame buffers hold sRGB-encoded values; lighting and blending in linear light need the decode
// and encode here. Negative inputs are mirrored (sign · f(|v|)) so out-of-gamut linear values from
// XYZ survive a round trip.
#pragma once

#include <array>
#include <cstdint>

namespace facet {

// IEC 61966-2-1: 12.92·v below 0.0031308, else 1.055·v^(1/2.4) − 0.055.
double srgb_encode(double linear) noexcept;
double srgb_decode(double encoded) noexcept;

// A display gamma γ: encode v^(1/γ), decode v^γ. γ must be positive.
double gamma_encode(double linear, double gamma);
double gamma_decode(double encoded, double gamma);

// The 256 decoded values of the 8-bit sRGB codes, for inner loops.
const std::array<float, 256>& srgb_decode_table() noexcept;
// Encodes linear light in [0, 1] (clamped) to the nearest 8-bit sRGB code.
std::uint8_t srgb_encode_8(float linear) noexcept;

}  // namespace facet
