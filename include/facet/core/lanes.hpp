// Lanes: arithmetic on four floats at once, for shaders that run over a batch of fragments.
//
// `F4` and `I4` are the compilers' vector extensions (GCC and Clang): +, −, ×, ÷ and
// comparisons work lane by lane, a comparison giving −1 (all bits) where it holds and 0 where
// not. The helpers below have scalar overloads too, so one template serves a single fragment
// (T = float) and a batch (T = F4) with the same sequence of IEEE operations in every lane; that
// is what keeps a batch's results identical to the single fragment's.
//
// pow, exp2 and log2 are polynomial approximations accurate to a few units in the sixth
// significant digit (far below 1/255), the precision GLSL asks of its built-ins.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#if defined(__SSE__)
#include <immintrin.h>
#endif

namespace facet::simd {

inline constexpr int kLanes = 4;

using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));

// The boolean of a comparison: bool for floats, a lane mask for F4.
template <typename T>
using Mask = decltype(T{} < T{});

inline F4 splat(float v) noexcept {
  return F4{v, v, v, v};
}

inline float select(bool m, float a, float b) noexcept {
  return m ? a : b;
}
inline F4 select(I4 m, F4 a, F4 b) noexcept {
  return reinterpret_cast<F4>((reinterpret_cast<I4>(a) & m) | (reinterpret_cast<I4>(b) & ~m));
}

inline float max(float a, float b) noexcept {
  return a > b ? a : b;
}
inline F4 max(F4 a, F4 b) noexcept {
  return select(a > b, a, b);
}
inline float min(float a, float b) noexcept {
  return a < b ? a : b;
}
inline F4 min(F4 a, F4 b) noexcept {
  return select(a < b, a, b);
}
inline float clamp01(float v) noexcept {
  return min(max(v, 0.0f), 1.0f);
}
inline F4 clamp01(F4 v) noexcept {
  return min(max(v, splat(0)), splat(1));
}

inline float sqrt(float v) noexcept {
  return std::sqrt(v);
}
inline F4 sqrt(F4 v) noexcept {
#if defined(__SSE__)
  return reinterpret_cast<F4>(_mm_sqrt_ps(reinterpret_cast<__m128>(v)));
#else
  return F4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}

namespace detail {

inline std::int32_t bits(float v) noexcept {
  return std::bit_cast<std::int32_t>(v);
}
inline I4 bits(F4 v) noexcept {
  return reinterpret_cast<I4>(v);
}
inline float from_bits(std::int32_t v) noexcept {
  return std::bit_cast<float>(v);
}
inline F4 from_bits(I4 v) noexcept {
  return reinterpret_cast<F4>(v);
}
inline float to_float(std::int32_t v) noexcept {
  return static_cast<float>(v);
}
inline F4 to_float(I4 v) noexcept {
  return __builtin_convertvector(v, F4);
}
inline std::int32_t truncate(float v) noexcept {
  return static_cast<std::int32_t>(v);
}
inline I4 truncate(F4 v) noexcept {
  return __builtin_convertvector(v, I4);
}

}  // namespace detail

// 1 where the mask holds, 0 elsewhere, as integers.
inline std::int32_t one_where(bool m) noexcept {
  return m ? 1 : 0;
}
inline I4 one_where(I4 m) noexcept {
  return -m;
}

// log2 of a positive, finite, normal x: x = m·2^e with m in [√½, √2), then
// log2 m = (2 / ln 2)·(s + s³/3 + s⁵/5 + s⁷/7 + s⁹/9), s = (m − 1) / (m + 1), |s| ≤ 0.172.
template <typename T>
T log2(T x) noexcept {
  const auto b = detail::bits(x);
  T m = detail::from_bits((b & 0x007FFFFF) | 0x3F800000);  // [1, 2)
  const auto big = m > 1.41421356f;
  m = select(big, m * 0.5f, m);
  const T e = detail::to_float((b >> 23) - 127 + one_where(big));
  const T s = (m - 1.0f) / (m + 1.0f);
  const T s2 = s * s;
  const T series =
      s * (1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9)))));
  return e + series * 2.88539008f;  // 2 / ln 2
}

// 2^y for y in [−126, 127] (clamped there): 2^y = 2^i · e^t with i = y rounded to the nearest
// integer (adding and subtracting 1.5·2²³ rounds a float) and t = (y − i)·ln 2, |t| ≤ 0.347, by
// its Taylor series to t⁶.
template <typename T>
T exp2(T y) noexcept {
  y = min(max(y, T{} - 126.0f), T{} + 127.0f);
  const T i = (y + 12582912.0f) - 12582912.0f;
  const T t = (y - i) * 0.693147181f;
  const T e =
      1.0f + t * (1.0f + t * (0.5f + t * (1.0f / 6 +
                                          t * (1.0f / 24 + t * (1.0f / 120 + t * (1.0f / 720))))));
  return e * detail::from_bits((detail::truncate(i) + 127) << 23);
}

// x^y for x ≥ 0 and y ≥ 0, with 0^0 = 1 and 0^y = 0 for y > 0 (GLSL leaves 0^y undefined; this
// is what OpenGL's lighting needs).
template <typename T>
T pow(T x, float y) noexcept {
  if (y == 0) return T{} + 1.0f;
  const T r = exp2(log2(max(x, T{} + 1e-30f)) * y);
  return select(x > 0.0f, r, T{});
}

// A 3-vector of lanes: x, y and z of four vectors, or of one when T is float.
template <typename T>
struct Vec3 {
  T x, y, z;
};

template <typename T>
Vec3<T> broadcast(glm::vec3 v) noexcept {
  return {T{} + v.x, T{} + v.y, T{} + v.z};
}
template <typename T>
Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <typename T>
Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename T>
Vec3<T> operator-(const Vec3<T>& a) noexcept {
  return {-a.x, -a.y, -a.z};
}
template <typename T>
Vec3<T> operator*(const Vec3<T>& a, T s) noexcept {
  return {a.x * s, a.y * s, a.z * s};
}
template <typename T>
T dot(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T>
Vec3<T> select(Mask<T> m, const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
// a · s + c, with a uniform colour a: the accumulation of the lighting equation.
template <typename T>
Vec3<T> add_scaled(const Vec3<T>& c, glm::vec3 a, T s) noexcept {
  return {c.x + a.x * s, c.y + a.y * s, c.z + a.z * s};
}

}  // namespace facet::simd
