// sRGB and gamma transfer functions.
#include "facet/core/transfer.hpp"

#include <cmath>

#include "facet/core/error.hpp"

namespace facet {

double srgb_encode(double linear) noexcept {
  const double a = std::abs(linear);
  const double e = a <= 0.0031308 ? 12.92 * a : 1.055 * std::pow(a, 1.0 / 2.4) - 0.055;
  return std::copysign(e, linear);
}

double srgb_decode(double encoded) noexcept {
  const double a = std::abs(encoded);
  const double l = a <= 0.04045 ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4);
  return std::copysign(l, encoded);
}

double gamma_encode(double linear, double gamma) {
  if (!(gamma > 0) || !std::isfinite(gamma)) throw_invalid_argument("gamma", gamma, "must be > 0");
  return std::copysign(std::pow(std::abs(linear), 1.0 / gamma), linear);
}

double gamma_decode(double encoded, double gamma) {
  if (!(gamma > 0) || !std::isfinite(gamma)) throw_invalid_argument("gamma", gamma, "must be > 0");
  return std::copysign(std::pow(std::abs(encoded), gamma), encoded);
}

const std::array<float, 256>& srgb_decode_table() noexcept {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(srgb_decode(i / 255.0));
    return t;
  }();
  return table;
}

std::uint8_t srgb_encode_8(float linear) noexcept {
  const double c = linear > 0 ? (linear < 1 ? double(linear) : 1.0) : 0.0;  // NaN → 0
  return static_cast<std::uint8_t>(std::lround(255.0 * srgb_encode(c)));
}

}  // namespace facet
