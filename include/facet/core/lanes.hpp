// Lanes: arithmetic on four or eight floats at once, for shaders that run over a batch of
// fragments.
//
// `F4`/`I4` (SSE's width) and `F8`/`I8` (AVX's) are the compilers' vector extensions (GCC and
// Clang): +, −, ×, ÷ and comparisons work lane by lane, a comparison giving −1 (all bits) where
// it holds and 0 where not. The helpers below have scalar overloads too, so one template serves
// a single fragment (T = float) and a batch (T = F4 or F8) with the same sequence of IEEE
// operations in every lane; that is what keeps a batch's results identical to the single
// fragment's, whatever the width. (No fused multiply-adds: AVX2 code is compiled without FMA,
// and AVX-512 brings FMA with it, so Facet compiles with -ffp-contract=off, a usage requirement
// of facet::core, which keeps the compilers from fusing a product and a sum on their own.)
//
// The eight-lane code runs in one of two forms, chosen at run time: AVX2, and, where the
// processor has AVX-512 with its 256-bit forms (VL, BW, DQ), the same source compiled for
// AVX-512 — the same operations on the same eight lanes, in fewer instructions (a select in one
// ternary-logic instruction instead of three, comparisons into mask registers, broadcasts folded
// into the arithmetic, 32 vector registers instead of 16).
//
// pow, exp2 and log2 are polynomial approximations accurate to a few units in the sixth
// significant digit (far below 1/255), the precision GLSL asks of its built-ins.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <glm/vec3.hpp>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define FACET_SIMD_X86 1
// Code for eight lanes: functions with the first attribute run only where avx2() is true, with
// the second only where avx512() is.
#define FACET_TARGET_AVX2 [[gnu::target("avx2")]]
#define FACET_TARGET_AVX512 [[gnu::target("avx2,avx512f,avx512vl,avx512bw,avx512dq")]]
#else
#define FACET_SIMD_X86 0
#define FACET_TARGET_AVX2
#define FACET_TARGET_AVX512
#endif
// For the templates that take or return lanes by value: always inlined, so that inside AVX2 code
// an eight-float vector never crosses a call between code compiled with and without AVX (whose
// conventions for passing it differ).
#define FACET_LANE_INLINE [[gnu::always_inline]] inline

namespace facet::simd {

inline constexpr int kLanes = 4;

using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));
using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));

// The instruction sets lane code may use, each including the ones before it.
enum class Isa : std::uint8_t { kSse, kAvx2, kAvx512 };

// The widest set lane code may use whatever the processor has: tests lower it to compare the
// forms, benchmarks to time them.
inline Isa& isa_limit() noexcept {
  static Isa limit = Isa::kAvx512;
  return limit;
}

// Whether to run AVX2 code (eight lanes in one instruction): the processor has it (checked
// once) and isa_limit() allows it.
inline bool avx2() noexcept {
#if FACET_SIMD_X86
  static const bool has = __builtin_cpu_supports("avx2");
  return has && isa_limit() >= Isa::kAvx2;
#else
  return false;
#endif
}

// Whether to run eight-lane code compiled for AVX-512: the processor has AVX2 and AVX-512F with
// VL, BW and DQ (checked once), and isa_limit() allows it.
inline bool avx512() noexcept {
#if FACET_SIMD_X86
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f") &&
                          __builtin_cpu_supports("avx512vl") &&
                          __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  return has && isa_limit() >= Isa::kAvx512;
#else
  return false;
#endif
}

template <typename V>
concept FloatLanes = std::is_same_v<V, F4> || std::is_same_v<V, F8>;

// The boolean of a comparison: bool for floats, a lane mask for F4 and F8.
template <typename T>
using Mask = decltype(T{} < T{});

template <typename T>
inline constexpr int kWidth = sizeof(T) / sizeof(float);

inline float select(bool m, float a, float b) noexcept {
  return m ? a : b;
}
template <FloatLanes V>
FACET_LANE_INLINE V select(Mask<V> m, V a, V b) noexcept {
  using I = Mask<V>;
  return reinterpret_cast<V>((reinterpret_cast<I>(a) & m) | (reinterpret_cast<I>(b) & ~m));
}

// max(a, b) = a > b ? a : b and min(a, b) = a < b ? a : b, lane by lane: b where either is NaN,
// exactly as maxps and minps compute them, so the lanes take one instruction where a select
// takes a comparison and a blend.
inline float max(float a, float b) noexcept {
  return a > b ? a : b;
}
inline float min(float a, float b) noexcept {
  return a < b ? a : b;
}
#if FACET_SIMD_X86
inline F4 max(F4 a, F4 b) noexcept {
  return reinterpret_cast<F4>(_mm_max_ps(reinterpret_cast<__m128>(a), reinterpret_cast<__m128>(b)));
}
inline F4 min(F4 a, F4 b) noexcept {
  return reinterpret_cast<F4>(_mm_min_ps(reinterpret_cast<__m128>(a), reinterpret_cast<__m128>(b)));
}
FACET_TARGET_AVX2 inline F8 max(F8 a, F8 b) noexcept {
  return reinterpret_cast<F8>(
      _mm256_max_ps(reinterpret_cast<__m256>(a), reinterpret_cast<__m256>(b)));
}
FACET_TARGET_AVX2 inline F8 min(F8 a, F8 b) noexcept {
  return reinterpret_cast<F8>(
      _mm256_min_ps(reinterpret_cast<__m256>(a), reinterpret_cast<__m256>(b)));
}
#else
template <FloatLanes V>
FACET_LANE_INLINE V max(V a, V b) noexcept {
  return select(a > b, a, b);
}
template <FloatLanes V>
FACET_LANE_INLINE V min(V a, V b) noexcept {
  return select(a < b, a, b);
}
#endif
template <typename T>
FACET_LANE_INLINE T clamp01(T v) noexcept {
  return min(max(v, T{}), T{} + 1.0f);
}

inline float sqrt(float v) noexcept {
  return std::sqrt(v);
}
inline F4 sqrt(F4 v) noexcept {
#if FACET_SIMD_X86
  return reinterpret_cast<F4>(_mm_sqrt_ps(reinterpret_cast<__m128>(v)));
#else
  return F4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}
#if FACET_SIMD_X86
FACET_TARGET_AVX2 inline F8 sqrt(F8 v) noexcept {
  return reinterpret_cast<F8>(_mm256_sqrt_ps(reinterpret_cast<__m256>(v)));
}
#else
inline F8 sqrt(F8 v) noexcept {  // no AVX: per lane
  F8 r;
  for (int i = 0; i < 8; ++i) r[i] = std::sqrt(v[i]);
  return r;
}
#endif

namespace detail {

inline std::int32_t bits(float v) noexcept {
  return std::bit_cast<std::int32_t>(v);
}
template <FloatLanes V>
FACET_LANE_INLINE Mask<V> bits(V v) noexcept {
  return reinterpret_cast<Mask<V>>(v);
}
inline float from_bits(std::int32_t v) noexcept {
  return std::bit_cast<float>(v);
}
inline F4 from_bits(I4 v) noexcept {
  return reinterpret_cast<F4>(v);
}
FACET_LANE_INLINE F8 from_bits(I8 v) noexcept {
  return reinterpret_cast<F8>(v);
}
inline std::int32_t truncate(float v) noexcept {
  return static_cast<std::int32_t>(v);
}
template <FloatLanes V>
FACET_LANE_INLINE Mask<V> truncate(V v) noexcept {
  return __builtin_convertvector(v, Mask<V>);
}
inline float to_float(std::int32_t v) noexcept {
  return static_cast<float>(v);
}
inline F4 to_float(I4 v) noexcept {
  return __builtin_convertvector(v, F4);
}
FACET_LANE_INLINE F8 to_float(I8 v) noexcept {
  return __builtin_convertvector(v, F8);
}
}  // namespace detail

// The lanes where a mask holds, as bits (lane i → bit i).
FACET_LANE_INLINE unsigned lane_bits(I4 m) noexcept {
#if FACET_SIMD_X86
  return static_cast<unsigned>(_mm_movemask_ps(reinterpret_cast<__m128>(m)));
#else
  unsigned b = 0;
  for (int i = 0; i < 4; ++i) b |= m[i] ? 1u << i : 0u;
  return b;
#endif
}
// One instruction (vmovmskps). Only for code compiled for AVX2 or AVX-512 — a FACET_TARGET_AVX2
// or FACET_TARGET_AVX512 function and what it inlines, where all eight-lane code runs — since
// GCC expands the builtin only there. (Generic code instead compiles to two SSE movemasks of the
// halves, an extract and a shift.)
FACET_LANE_INLINE unsigned lane_bits(I8 m) noexcept {
#if FACET_SIMD_X86
  return static_cast<unsigned>(__builtin_ia32_movmskps256(reinterpret_cast<F8>(m)));
#else
  const I4 lo = __builtin_shufflevector(m, m, 0, 1, 2, 3);
  const I4 hi = __builtin_shufflevector(m, m, 4, 5, 6, 7);
  return lane_bits(lo) | lane_bits(hi) << 4;
#endif
}

// 0, 1, 2, … in the lanes of V.
template <typename V>
FACET_LANE_INLINE V lane_index() noexcept {
  V v{};
  for (int i = 0; i < static_cast<int>(sizeof(V) / sizeof(v[0])); ++i)
    v[i] = static_cast<std::remove_cvref_t<decltype(v[0])>>(i);
  return v;
}

namespace detail {

// 1 where the mask holds, 0 elsewhere, as integers.
inline std::int32_t one_where(bool m) noexcept {
  return m ? 1 : 0;
}
inline I4 one_where(I4 m) noexcept {
  return -m;
}
FACET_LANE_INLINE I8 one_where(I8 m) noexcept {
  return -m;
}

}  // namespace detail

// log2 of a positive, finite, normal x: x = m·2^e with m in [√½, √2), then
// log2 m = (2 / ln 2)·(s + s³/3 + s⁵/5 + s⁷/7 + s⁹/9), s = (m − 1) / (m + 1), |s| ≤ 0.172.
template <typename T>
FACET_LANE_INLINE T log2(T x) noexcept {
  const auto b = detail::bits(x);
  T m = detail::from_bits((b & 0x007FFFFF) | 0x3F800000);  // [1, 2)
  const auto big = m > 1.41421356f;
  m = select(big, m * 0.5f, m);
  const T e = detail::to_float((b >> 23) - 127 + detail::one_where(big));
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
FACET_LANE_INLINE T exp2(T y) noexcept {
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
FACET_LANE_INLINE T pow(T x, float y) noexcept {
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
FACET_LANE_INLINE Vec3<T> broadcast(glm::vec3 v) noexcept {
  return {T{} + v.x, T{} + v.y, T{} + v.z};
}
template <typename T>
FACET_LANE_INLINE Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <typename T>
FACET_LANE_INLINE Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename T>
FACET_LANE_INLINE Vec3<T> operator-(const Vec3<T>& a) noexcept {
  return {-a.x, -a.y, -a.z};
}
template <typename T>
FACET_LANE_INLINE Vec3<T> operator*(const Vec3<T>& a, T s) noexcept {
  return {a.x * s, a.y * s, a.z * s};
}
template <typename T>
FACET_LANE_INLINE T dot(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T>
FACET_LANE_INLINE Vec3<T> select(Mask<T> m, const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
// a · s + c, with a uniform colour a: the accumulation of the lighting equation.
template <typename T>
FACET_LANE_INLINE Vec3<T> add_scaled(const Vec3<T>& c, glm::vec3 a, T s) noexcept {
  return {c.x + a.x * s, c.y + a.y * s, c.z + a.z * s};
}

}  // namespace facet::simd
