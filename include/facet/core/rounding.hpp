// Rounding to integers for pixel and sub-pixel coordinates, without calls into the maths
// library: on the x86-64 baseline (no SSE4.1 rounding instruction) std::floor, std::ceil and
// std::llround are function calls, which dominate inner loops of scan conversion and triangle
// setup. The argument must lie within the range of the result.
#pragma once

#include <cstdint>

namespace facet {

constexpr int floor_to_int(double v) noexcept {
  const int i = static_cast<int>(v);  // truncates towards zero
  return i > v ? i - 1 : i;
}

constexpr int ceil_to_int(double v) noexcept {
  const int i = static_cast<int>(v);
  return i < v ? i + 1 : i;
}

// std::llround (halves away from zero) inline, for |v| < 2⁶³: the integer part, then the
// fraction, which v − trunc(v) gives exactly.
constexpr std::int64_t round_half_away(double v) noexcept {
  const auto whole = static_cast<std::int64_t>(v);
  const double fraction = v - static_cast<double>(whole);
  return whole + (fraction >= 0.5 ? 1 : 0) - (fraction <= -0.5 ? 1 : 0);
}

}  // namespace facet
