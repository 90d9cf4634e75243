// What each arithmetic instruction of the IR computes on one lane's 32-bit scalars: the single
// definition that constant folding (builder.cpp) and the interpreter both use, so that a folded
// constant is the value the shader would have computed. The elementary functions are
// elementary.hpp's, which the JIT computes with the same operations.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "elementary.hpp"
#include "facet/glsl/ir.hpp"

namespace facet::glsl {

namespace detail {

inline float f(std::uint32_t bits) noexcept {
  return std::bit_cast<float>(bits);
}
inline std::int32_t i(std::uint32_t bits) noexcept {
  return std::bit_cast<std::int32_t>(bits);
}
inline std::uint32_t bits(float x) noexcept {
  return std::bit_cast<std::uint32_t>(x);
}
inline std::uint32_t bits(std::int32_t x) noexcept {
  return std::bit_cast<std::uint32_t>(x);
}
inline std::uint32_t bits(bool x) noexcept {
  return x ? 1u : 0u;
}

// A float to an integer type toward zero, saturating, NaN to 0 (C++ leaves these undefined).
template <typename Int>
Int saturate(float x) noexcept {
  if (std::isnan(x)) return 0;
  if (x <= static_cast<float>(std::numeric_limits<Int>::min()))
    return std::numeric_limits<Int>::min();
  if (x >= static_cast<float>(std::numeric_limits<Int>::max()))
    return std::numeric_limits<Int>::max();
  return static_cast<Int>(x);
}

inline float sign(float x) noexcept {
  return x > 0 ? 1.0f : x < 0 ? -1.0f : x;
}

}  // namespace detail

// One lane of instruction `op` on operands a, b, c.
template <Op op>
std::uint32_t evaluate(std::uint32_t a, std::uint32_t b, std::uint32_t c) noexcept {
  using detail::bits;
  using detail::f;
  using detail::i;
  constexpr auto kMin = std::numeric_limits<std::int32_t>::min();
  // clang-format off
  if constexpr (op == Op::kFAdd) return bits(f(a) + f(b));
  else if constexpr (op == Op::kFSub) return bits(f(a) - f(b));
  else if constexpr (op == Op::kFMul) return bits(f(a) * f(b));
  else if constexpr (op == Op::kFDiv) return bits(f(a) / f(b));
  else if constexpr (op == Op::kFNeg) return a ^ 0x80000000u;
  else if constexpr (op == Op::kFAbs) return a & 0x7fffffffu;
  else if constexpr (op == Op::kFSign) return bits(detail::sign(f(a)));
  else if constexpr (op == Op::kFMin) return bits(f(b) < f(a) ? f(b) : f(a));
  else if constexpr (op == Op::kFMax) return bits(f(a) < f(b) ? f(b) : f(a));
  else if constexpr (op == Op::kFFloor) return bits(std::floor(f(a)));
  else if constexpr (op == Op::kFCeil) return bits(std::ceil(f(a)));
  else if constexpr (op == Op::kFTrunc) return bits(std::trunc(f(a)));
  else if constexpr (op == Op::kFRound) return bits(std::round(f(a)));
  else if constexpr (op == Op::kFRoundEven) return bits(std::nearbyint(f(a)));
  else if constexpr (op == Op::kFFract) return bits(f(a) - std::floor(f(a)));
  else if constexpr (op == Op::kFMod) return bits(f(a) - f(b) * std::floor(f(a) / f(b)));
  else if constexpr (op == Op::kFFma) return bits(std::fma(f(a), f(b), f(c)));
  else if constexpr (op == Op::kFSqrt) return bits(std::sqrt(f(a)));
  else if constexpr (op == Op::kFInverseSqrt) return bits(1.0f / std::sqrt(f(a)));
  else if constexpr (elementary::computes(op)) return bits(elementary::of(op, f(a), f(b)));
  else if constexpr (op == Op::kFIsNan) return bits(std::isnan(f(a)));
  else if constexpr (op == Op::kFIsInf) return bits(std::isinf(f(a)));
  else if constexpr (op == Op::kIAdd) return a + b;
  else if constexpr (op == Op::kISub) return a - b;
  else if constexpr (op == Op::kIMul) return a * b;
  else if constexpr (op == Op::kIDiv) return b == 0 ? 0 : (i(a) == kMin && i(b) == -1) ? a : bits(i(a) / i(b));
  else if constexpr (op == Op::kIMod) return b == 0 ? 0 : (i(a) == kMin && i(b) == -1) ? 0 : bits(i(a) % i(b));
  else if constexpr (op == Op::kUDiv) return b == 0 ? 0 : a / b;
  else if constexpr (op == Op::kUMod) return b == 0 ? 0 : a % b;
  else if constexpr (op == Op::kINeg) return 0u - a;
  else if constexpr (op == Op::kIAbs) return i(a) < 0 ? 0u - a : a;
  else if constexpr (op == Op::kISign) return bits(i(a) > 0 ? 1 : i(a) < 0 ? -1 : 0);
  else if constexpr (op == Op::kIMin) return i(b) < i(a) ? b : a;
  else if constexpr (op == Op::kIMax) return i(a) < i(b) ? b : a;
  else if constexpr (op == Op::kUMin) return b < a ? b : a;
  else if constexpr (op == Op::kUMax) return a < b ? b : a;
  else if constexpr (op == Op::kShl) return a << (b & 31);
  else if constexpr (op == Op::kShrS) return bits(i(a) >> (b & 31));
  else if constexpr (op == Op::kShrU) return a >> (b & 31);
  else if constexpr (op == Op::kAnd) return a & b;
  else if constexpr (op == Op::kOr) return a | b;
  else if constexpr (op == Op::kXor) return a ^ b;
  else if constexpr (op == Op::kNot) return ~a;
  else if constexpr (op == Op::kBNot) return 1u - a;
  else if constexpr (op == Op::kFEq) return bits(f(a) == f(b));
  else if constexpr (op == Op::kFNe) return bits(f(a) != f(b));
  else if constexpr (op == Op::kFLt) return bits(f(a) < f(b));
  else if constexpr (op == Op::kFLe) return bits(f(a) <= f(b));
  else if constexpr (op == Op::kFGt) return bits(f(a) > f(b));
  else if constexpr (op == Op::kFGe) return bits(f(a) >= f(b));
  else if constexpr (op == Op::kIEq) return bits(a == b);
  else if constexpr (op == Op::kINe) return bits(a != b);
  else if constexpr (op == Op::kILt) return bits(i(a) < i(b));
  else if constexpr (op == Op::kILe) return bits(i(a) <= i(b));
  else if constexpr (op == Op::kIGt) return bits(i(a) > i(b));
  else if constexpr (op == Op::kIGe) return bits(i(a) >= i(b));
  else if constexpr (op == Op::kULt) return bits(a < b);
  else if constexpr (op == Op::kULe) return bits(a <= b);
  else if constexpr (op == Op::kUGt) return bits(a > b);
  else if constexpr (op == Op::kUGe) return bits(a >= b);
  else if constexpr (op == Op::kSelect) return a != 0 ? b : c;
  else if constexpr (op == Op::kIToF) return bits(static_cast<float>(i(a)));
  else if constexpr (op == Op::kUToF) return bits(static_cast<float>(a));
  else if constexpr (op == Op::kFToI) return bits(detail::saturate<std::int32_t>(f(a)));
  else if constexpr (op == Op::kFToU) return detail::saturate<std::uint32_t>(f(a));
  else if constexpr (op == Op::kBitcast) return a;
  else static_assert(op == Op::kConstant, "not an arithmetic instruction");
  // clang-format on
  return a;
}

namespace detail {

template <typename Fn, std::size_t... I>
bool with_arithmetic(Op op, Fn& fn, std::index_sequence<I...>) {
  constexpr auto kFirst = static_cast<std::size_t>(Op::kFAdd);
  const auto k = static_cast<std::size_t>(op) - kFirst;
  return (
      (k == I ? (fn(std::integral_constant<Op, static_cast<Op>(kFirst + I)>{}), true) : false) ||
      ...);
}

}  // namespace detail

// Calls fn(std::integral_constant<Op, op>{}) for an arithmetic instruction's op (those from
// kFAdd to kBitcast, which ir.hpp keeps together) and returns true, or returns false for the
// others (memory, control flow, constants).
template <typename Fn>
bool with_arithmetic(Op op, Fn&& fn) {
  constexpr auto kCount =
      static_cast<std::size_t>(Op::kBitcast) - static_cast<std::size_t>(Op::kFAdd) + 1;
  return detail::with_arithmetic(op, fn, std::make_index_sequence<kCount>{});
}

}  // namespace facet::glsl
