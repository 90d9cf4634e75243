// Floor and ceiling to int for pixel coordinates, without calls into the maths library: on the
// x86-64 baseline (no SSE4.1 rounding instruction) std::floor and std::ceil are function calls,
// which dominate inner loops of scan conversion. The argument must lie within the range of int.
#pragma once

namespace facet {

constexpr int floor_to_int(double v) noexcept {
  const int i = static_cast<int>(v);  // truncates towards zero
  return i > v ? i - 1 : i;
}

constexpr int ceil_to_int(double v) noexcept {
  const int i = static_cast<int>(v);
  return i < v ? i + 1 : i;
}

}  // namespace facet
