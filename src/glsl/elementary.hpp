// The elementary functions of GLSL's built-ins — exp2, log2, sin, cos, tan, atan and those made of
// them — each written once, as a template over its number type: float in the interpreter and in
// constant folding (scalar_ops.hpp), vectors of LLVM values in the JIT (jit.cpp). Both run the
// same IEEE operations in the same order, with no fused ones, so that the JIT's lanes compute
// what the interpreter computes, bit for bit, and in vector instructions: the C library's
// functions are scalar calls, and no vector library gives the scalar's bits.
//
// The methods are Cephes' (range reduction, then a polynomial on a short interval): exp2 to
// 2^f on [−½, ½], log2 through atanh's series in (m − 1)/(m + 1) on [√½, √2], sin and cos on
// [−π/4, π/4] after subtracting multiples of π/2 in three parts, atan on [0, tan π/8] after
// reflections. Their errors, which tests/glsl/elementary_test.cpp holds them to, are within
// GLSL's limits (GLSL 4.60 §4.7.1): exp2 and exp within 3 + 2·|x| ulp, log2 and log within 3 ulp
// (2^−21 absolute on [½, 2]), sin and cos within 2^−11 absolute (far less in fact, to about
// 2^16 · π/2, beyond which they lose accuracy but stay in [−1, 1]); pow, tan, the inverse and the
// hyperbolic functions inherit theirs, as GLSL defines them (pow: exp2's at y · log2 x, with
// log2's error carried by y).
//
// A number type T provides T ± × ÷ T and with float on either side, −T, comparisons to a mask
// type, and the functions below (floor_of, select, bits_of, from_bits, to_int, to_real, sqrt_of,
// is_nan, either, constant); its integers (bits_of's) provide + and − with integers of
// their kind and int, and << and >> by int.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "facet/glsl/ir.hpp"

namespace facet::glsl::elementary {

// The scalar number type's functions.
inline float floor_of(float x) noexcept {
  return std::floor(x);
}
inline float sqrt_of(float x) noexcept {
  return std::sqrt(x);
}
inline float select(bool m, float a, float b) noexcept {
  return m ? a : b;
}
inline std::int32_t bits_of(float x) noexcept {
  return std::bit_cast<std::int32_t>(x);
}
inline float from_bits(std::int32_t i) noexcept {
  return std::bit_cast<float>(i);
}
// Toward zero; callers keep x inside int's range.
inline std::int32_t to_int(float x) noexcept {
  return static_cast<std::int32_t>(x);
}
inline float to_real(std::int32_t i) noexcept {
  return static_cast<float>(i);
}
inline bool is_nan(float x) noexcept {
  return std::isnan(x);
}
inline bool either(bool a, bool b) noexcept {
  return a || b;
}
// The constant c as a number of x's type.
inline float constant(float /*like*/, float c) noexcept {
  return c;
}

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kHalfPi = 1.57079632679489661923f;
inline constexpr float kQuarterPi = 0.78539816339744830962f;

// 2^x = 2^n · 2^f, n the integer nearest x, f = x − n in [−½, ½] by Cephes' polynomial; 2^n
// made in two halves so that the ends (denormals, overflow to ∞) come out right.
template <typename T>
T exp2(T x) {
  const auto nan = is_nan(x);
  T c = select(x < -150.0f, constant(x, -150.0f), select(x > 129.0f, constant(x, 129.0f), x));
  c = select(nan, constant(x, 0.0f), c);
  const T n = floor_of(c + 0.5f);
  const T f = c - n;
  T p = f * 1.535336188319500e-4f + 1.339887440266574e-3f;
  p = p * f + 9.618437357674640e-3f;
  p = p * f + 5.550332471162809e-2f;
  p = p * f + 2.402264791363012e-1f;
  p = p * f + 6.931472028550421e-1f;
  p = p * f + 1.0f;
  const auto k = to_int(n);
  const auto low = k >> 1;
  const auto high = k - low;
  const T r = p * from_bits((low + 127) << 23) * from_bits((high + 127) << 23);
  return select(nan, x, r);
}

// log2 x = e + log2 m, x = m · 2^e with m in [√½, √2); log2 m = (2 / ln 2) · atanh t,
// t = (m − 1) / (m + 1), by atanh's series to t⁹.
template <typename T>
T log2(T x) {
  const auto tiny = x < 1.17549435e-38f;  // a denormal, scaled up first
  const T scaled = select(tiny, x * 8388608.0f, x);
  const auto b = bits_of(scaled);
  const T e =
      to_real(((b >> 23) & 0xff) - 127) - select(tiny, constant(x, 23.0f), constant(x, 0.0f));
  T m = from_bits((b & 0x7fffff) | 0x3f800000);
  const auto big = m > 1.41421356f;
  m = select(big, m * 0.5f, m);
  const T t = (m - 1.0f) / (m + 1.0f);
  const T t2 = t * t;
  T s = t2 * 0.32059889797532520f + 0.41219858311113238f;  // (2 / ln 2) / 9, / 7
  s = s * t2 + 0.57707801635558536f;                       // / 5
  s = s * t2 + 0.96179669392597560f;                       // / 3
  s = s * t2 + 2.88539008177792681f;                       // 2 / ln 2
  const T r = (e + select(big, constant(x, 1.0f), constant(x, 0.0f))) + t * s;
  // 0 to −∞, below 0 to NaN, ∞ and NaN to themselves.
  const T inf = constant(x, kInf);
  return select(x == 0.0f, -inf,
                select(x < 0.0f, constant(x, kNaN), select(either(x == inf, is_nan(x)), x, r)));
}

template <typename T>
T exp(T x) {
  return exp2(x * 1.44269504088896341f);
}
template <typename T>
T log(T x) {
  return log2(x) * 0.69314718055994531f;
}
// GLSL's pow: exp2(y · log2 x), undefined for x < 0 and for x = 0 with y ≤ 0.
template <typename T>
T pow(T x, T y) {
  return exp2(y * log2(x));
}

// The parts of x = k · π/2 + r: r in [−π/4, π/4] (π/2 in three parts, the first two short
// enough that k times them is exact for |k| < 2^16), and k's quarter q = k mod 4 in 0 … 3; the
// polynomials of sin r and cos r. Infinities and NaN give NaN.
template <typename T>
using MaskOf = decltype(is_nan(std::declval<T>()));

template <typename T>
struct Quarters {
  T sin_r, cos_r, q;
  MaskOf<T> finite;

  explicit Quarters(T x) : finite(x - x == 0.0f) {
    const T safe = select(finite, x, constant(x, 0.0f));
    const T k = floor_of(safe * 0.63661977236758134f + 0.5f);
    T r = ((safe - k * 1.5703125f) - k * 4.837512969970703125e-4f) - k * 7.54978995489188216e-8f;
    // (k's rounding may leave r a little past ±π/4, where the polynomials still hold. Past 2^16
    // quarter turns k's products round too and r may be anything: kept inside [−1, 1], so that
    // the values, inaccurate there, are still sines and cosines.)
    r = select(r > 1.0f, constant(x, 1.0f), select(r < -1.0f, constant(x, -1.0f), r));
    q = k - floor_of(k * 0.25f) * 4.0f;
    const T z = r * r;
    T s = z * -1.9515295891e-4f + 8.3321608736e-3f;
    s = s * z - 1.6666654611e-1f;
    sin_r = r + r * z * s;
    T c = z * 2.443315711809948e-5f - 1.388731625493765e-3f;
    c = c * z + 4.166664568298827e-2f;
    cos_r = (1.0f - z * 0.5f) + z * z * c;
  }

  // The function of r that quarter q's parity picks, negated where `negative`.
  T pick(MaskOf<T> odd, MaskOf<T> negative) const {
    const T v = select(odd, cos_r, sin_r);
    return select(finite, select(negative, -v, v), constant(v, kNaN));
  }
};

template <typename T>
T sin(T x) {
  const Quarters<T> p(x);
  return p.pick(either(p.q == 1.0f, p.q == 3.0f), p.q >= 2.0f);
}
template <typename T>
T cos(T x) {
  const Quarters<T> p(x);
  const T c = p.pick(either(p.q == 0.0f, p.q == 2.0f), either(p.q == 1.0f, p.q == 2.0f));
  return c;
}
// tan r in even quarters, −cot r in odd ones.
template <typename T>
T tan(T x) {
  const Quarters<T> p(x);
  const auto odd = either(p.q == 1.0f, p.q == 3.0f);
  const T t = select(odd, -p.cos_r / p.sin_r, p.sin_r / p.cos_r);
  return select(p.finite, t, constant(x, kNaN));
}

// atan x: |x| reflected to [0, tan π/8] (through π/2 − atan(1/|x|) above tan 3π/8 and
// π/4 + atan((|x| − 1)/(|x| + 1)) above tan π/8), Cephes' polynomial, the sign back.
template <typename T>
T atan(T x) {
  const auto negative = x < 0.0f;
  const T a = select(negative, -x, x);
  const auto big = a > 2.414213562373095f, middle = a > 0.4142135623730950f;
  const T base =
      select(big, constant(x, kHalfPi), select(middle, constant(x, kQuarterPi), constant(x, 0.0f)));
  const T y = select(big, -1.0f / a, select(middle, (a - 1.0f) / (a + 1.0f), a));
  const T z = y * y;
  T p = z * 8.05374449538e-2f - 1.38776856032e-1f;
  p = p * z + 1.99777106478e-1f;
  p = p * z - 3.33329491539e-1f;
  const T r = base + (p * z * y + y);
  return select(negative, -r, r);
}

// atan(y, x) in (−π, π]: atan(y / x), moved by π where x < 0; ±π/2 where x = 0 (0 where y is
// too, where GLSL leaves it undefined).
template <typename T>
T atan2(T y, T x) {
  const T r = atan(y / x);
  const T turned = select(x < 0.0f, r + select(y < 0.0f, constant(x, -kPi), constant(x, kPi)), r);
  const T axis = select(y < 0.0f, constant(x, -kHalfPi),
                        select(y > 0.0f, constant(x, kHalfPi), constant(x, 0.0f)));
  return select(x == 0.0f, axis, turned);
}

// asin and acos through atan(y, x) of the sides of the right triangle, (1 − x)(1 + x) keeping
// the root accurate near ±1.
template <typename T>
T asin(T x) {
  return atan2(x, sqrt_of((1.0f - x) * (1.0f + x)));
}
template <typename T>
T acos(T x) {
  return atan2(sqrt_of((1.0f - x) * (1.0f + x)), x);
}

// The hyperbolic functions and their inverses, by their definitions in exp and log.
template <typename T>
T sinh(T x) {
  return (exp(x) - exp(-x)) * 0.5f;
}
template <typename T>
T cosh(T x) {
  return (exp(x) + exp(-x)) * 0.5f;
}
// (e^2x − 1) / (e^2x + 1), ±1 past |x| = 9, where e^2x + 1 rounds to e^2x (and ∞ / ∞ would be NaN).
template <typename T>
T tanh(T x) {
  const T e = exp(x * 2.0f);
  const T r = (e - 1.0f) / (e + 1.0f);
  return select(x > 9.0f, constant(x, 1.0f), select(x < -9.0f, constant(x, -1.0f), r));
}
template <typename T>
T asinh(T x) {
  const auto negative = x < 0.0f;
  const T a = select(negative, -x, x);
  const T r = log(a + sqrt_of(a * a + 1.0f));
  return select(negative, -r, r);
}
template <typename T>
T acosh(T x) {
  return log(x + sqrt_of(x * x - 1.0f));
}
template <typename T>
T atanh(T x) {
  return log((1.0f + x) / (1.0f - x)) * 0.5f;
}

// Whether instruction op is one of these (kFSin to kFLog2, which ir.hpp keeps together).
constexpr bool computes(Op op) noexcept {
  return op >= Op::kFSin && op <= Op::kFLog2;
}

// What instruction op computes on x (and y, its second operand where it has one).
template <typename T>
T of(Op op, T x, T y) {
  // clang-format off
  switch (op) {
    case Op::kFSin: return sin(x);
    case Op::kFCos: return cos(x);
    case Op::kFTan: return tan(x);
    case Op::kFAsin: return asin(x);
    case Op::kFAcos: return acos(x);
    case Op::kFAtan: return atan(x);
    case Op::kFAtan2: return atan2(x, y);
    case Op::kFSinh: return sinh(x);
    case Op::kFCosh: return cosh(x);
    case Op::kFTanh: return tanh(x);
    case Op::kFAsinh: return asinh(x);
    case Op::kFAcosh: return acosh(x);
    case Op::kFAtanh: return atanh(x);
    case Op::kFPow: return pow(x, y);
    case Op::kFExp: return exp(x);
    case Op::kFLog: return log(x);
    case Op::kFExp2: return exp2(x);
    default: return log2(x);
  }
  // clang-format on
}

}  // namespace facet::glsl::elementary
