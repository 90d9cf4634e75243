// Triangle setup: a clipped triangle's window-space vertices become three edge functions in
// fixed point (8 sub-pixel bits) with the top-left fill rule, a pixel bounding box, and the
// plane equations of depth, 1/w and every varying.
//
// Edge k is the one opposite vertex k. With the vertices ordered counter-clockwise (y up),
// E_k(p) = (v_{k+2} − v_{k+1}) × (p − v_{k+1}) is positive inside and E_k(v_k) is twice the
// area, so λ_k = E_k / (2·area) are the barycentric coordinates of p. A pixel is covered when its
// centre (x + ½, y + ½) has E_k > 0 for every edge, or E_k = 0 on a top or left edge: a left edge
// runs downwards (counter-clockwise, y up), a top edge is horizontal and runs leftwards. This
// makes triangles that share an edge cover each pixel along it exactly once.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "facet/core/lanes.hpp"
#include "facet/core/rounding.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/shader.hpp"

namespace facet::pipeline {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixel = 1 << kSubpixelBits;

// A vertex after the perspective division and the viewport transform.
template <int N>
struct WindowVertex {
  double x = 0, y = 0;  // window coordinates, pixels
  float z = 0;          // window depth, in the depth range
  float inv_w = 1;      // 1 / clip w
  std::array<float, N> varyings{};
};

// The pixels a setup may cover, [x0, x1) × [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const noexcept { return x0 >= x1 || y0 >= y1; }
  PixelRect intersect(const PixelRect& r) const noexcept {
    return {std::max(x0, r.x0), std::max(y0, r.y0), std::min(x1, r.x1), std::min(y1, r.y1)};
  }
};

// f(λ1, λ2) = f0 + λ1·d1 + λ2·d2, the value of a linear quantity from vertex 0's value and the
// differences to vertices 1 and 2.
struct Plane {
  float f0 = 0, d1 = 0, d2 = 0;
  // (T float, or a simd:: vector of them: every lane the float's operations. Always inlined, as
  // every function taking lanes by value: lanes.hpp's FACET_LANE_INLINE.)
  template <typename T>
  FACET_LANE_INLINE T at(T l1, T l2) const noexcept {
    return f0 + l1 * d1 + l2 * d2;
  }
  static Plane through(float v0, float v1, float v2) noexcept { return {v0, v1 - v0, v2 - v0}; }
};

// Window coordinates setup represents: |x|, |y| below 2²¹ pixels (the renderer's viewport
// bounds keep every vertex inside), so that the edges' coefficients fit 32 bits and their values
// at any such pixel 64.
inline constexpr double kMaxWindowCoordinate = 0x1p21;

// (Ordered by alignment, without padding but at the end: the tiles read every setup they draw
// from memory, so its size is what a small triangle's rasterization waits for. For N = 3, 144
// bytes.)
template <int N>
struct TriangleSetup {
  std::int64_t c[3];        // E_k(X, Y) = a_k·X + b_k·Y + c_k, X and Y in 1/256 pixel
  std::int32_t a[3], b[3];  // (|a_k|, |b_k| < 2³¹; a product with X or Y needs 64 bits)
  float inv_area = 0;       // 1 / E_k(v_k)
  PixelRect bounds;
  Plane z, inv_w;
  std::array<Plane, N> varyings;
  float depth_offset = 0;  // polygon offset
  std::int8_t bias[3];     // 0 on top-left edges, −1 elsewhere: covered iff E_k + bias ≥ 0
  std::array<bool, N> perspective{};  // smooth varyings: interpolate v/w, then multiply by w
  bool front_facing = true;
  bool derivatives = false;  // fill in the fragments' ddx and ddy
  // Every edge function stays below 2²⁹ in magnitude at the pixel centres within 30 columns of
  // the vertices' pixel box, in its rows and the one below and above: all that the lane
  // rasterizer evaluates for a tile, which then need not check that its edges fit 32-bit lanes
  // (edges_fit_int32).
  bool compact = false;
};

// The window depth's change per pixel in x and in y (polygon offset's slopes): ∂λ_k/∂x is
// a_k·256 / area per pixel (a_k per sub-pixel unit), likewise for y with b_k.
template <int N>
glm::vec2 depth_slopes(const TriangleSetup<N>& t) noexcept {
  const float px = static_cast<float>(kSubpixel) * t.inv_area;
  return {(t.z.d1 * static_cast<float>(t.a[1]) + t.z.d2 * static_cast<float>(t.a[2])) * px,
          (t.z.d1 * static_cast<float>(t.b[1]) + t.z.d2 * static_cast<float>(t.b[2])) * px};
}

// The barycentrics (λ1, λ2) of pixel (x, y)'s centre, inside the triangle or not.
template <int N>
glm::vec2 barycentrics_at(const TriangleSetup<N>& t, int x, int y) noexcept {
  const std::int64_t px = x * kSubpixel + kSubpixel / 2, py = y * kSubpixel + kSubpixel / 2;
  return {static_cast<float>(t.a[1] * px + t.b[1] * py + t.c[1]) * t.inv_area,
          static_cast<float>(t.a[2] * px + t.b[2] * py + t.c[2]) * t.inv_area};
}

// Varying u at barycentrics (λ1, λ2), where the interpolated 1/w is 1 / w: a smooth one
// divided back by it. (T float, or a simd:: vector of them.)
template <int N, typename T>
FACET_LANE_INLINE T varying_at(const TriangleSetup<N>& t, std::size_t u, T l1, T l2, T w) noexcept {
  const T v = t.varyings[u].at(l1, l2);
  return t.perspective[u] ? v * w : v;
}

// Every varying at barycentrics (λ1, λ2); returns the interpolated 1/w.
template <int N>
float varyings_at(const TriangleSetup<N>& t, float l1, float l2,
                  std::type_identity_t<std::array<float, N>>& v) noexcept {
  const float q = t.inv_w.at(l1, l2);
  const float w = 1.0f / q;
  for (int i = 0; i < N; ++i) {
    const auto u = static_cast<std::size_t>(i);
    v[u] = varying_at(t, u, l1, l2, w);
  }
  return q;
}

// Fills in the fragment at pixel (x, y) whose centre has barycentrics (λ1, λ2) and depth z: the
// varyings (smooth ones divided back by the interpolated 1/w) and gl_FragCoord.
// With derivatives on, ddx and ddy come from the varyings at the pixels of the fragment's 2×2
// quad, which the plane equations give whether or not those pixels are covered (a GPU's helper
// invocations).
template <int N>
void interpolate(const TriangleSetup<N>& t, int x, int y, float l1, float l2, float z,
                 Fragment<N>& f) noexcept {
  const float q = varyings_at(t, l1, l2, f.varyings);
  f.frag_coord = {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, z, q};
  if (!t.derivatives) return;
  const int qx = x & ~1, qy = y & ~1;
  std::array<float, N> v00, v10, v01;
  const glm::vec2 b00 = barycentrics_at(t, qx, qy), b10 = barycentrics_at(t, qx + 1, qy),
                  b01 = barycentrics_at(t, qx, qy + 1);
  varyings_at(t, b00.x, b00.y, v00);
  varyings_at(t, b10.x, b10.y, v10);
  varyings_at(t, b01.x, b01.y, v01);
  for (std::size_t u = 0; u < static_cast<std::size_t>(N); ++u) {
    f.ddx[u] = v10[u] - v00[u];
    f.ddy[u] = v01[u] - v00[u];
  }
}

// ⌊n / d⌋ for d > 0.
constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d) noexcept {
  return n >= 0 ? n / d : -((-n + d - 1) / d);
}

// Sets up the triangle; returns false for one with zero area, no pixel inside `clip` or a
// vertex beyond kMaxWindowCoordinate.
// `provoking` (0..2) is the vertex whose values flat varyings take. `front_ccw` says which
// winding is front-facing; the caller culls from front_facing. `ties` says which edges own the
// pixel centres that lie on them (render_state.hpp's TieRule).
template <int N>
bool setup_triangle(const WindowVertex<N>& w0, const WindowVertex<N>& w1, const WindowVertex<N>& w2,
                    int provoking, const VaryingLayout<N>& layout, bool front_ccw,
                    const PixelRect& clip, TriangleSetup<N>& t,
                    TieRule ties = TieRule::kTopLeft) noexcept {
  const WindowVertex<N>* v[3] = {&w0, &w1, &w2};
  std::int64_t X[3], Y[3];
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(v[k]->x) < kMaxWindowCoordinate && std::abs(v[k]->y) < kMaxWindowCoordinate))
      return false;
    X[k] = round_half_away(v[k]->x * kSubpixel);
    Y[k] = round_half_away(v[k]->y * kSubpixel);
  }
  std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) return false;
  t.front_facing = (area > 0) == front_ccw;
  if (area < 0) {  // make it counter-clockwise
    std::swap(v[1], v[2]);
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    if (provoking != 0) provoking = 3 - provoking;
    area = -area;
  }
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const std::int64_t dx = X[j] - X[i], dy = Y[j] - Y[i];
    t.a[k] = static_cast<std::int32_t>(-dy);
    t.b[k] = static_cast<std::int32_t>(dx);
    t.c[k] = dy * X[i] - dx * Y[i];
    // Counter-clockwise with y up: left edges run down, top edges leftwards, bottom edges
    // rightwards.
    const bool owns = dy < 0 || (dy == 0 && (ties == TieRule::kTopLeft ? dx < 0 : dx > 0));
    t.bias[k] = owns ? 0 : -1;
  }
  // The pixels the vertices' extent overlaps (a superset of those whose centre, or any
  // multisample position, it contains).
  const std::int64_t xmin = std::min({X[0], X[1], X[2]}), xmax = std::max({X[0], X[1], X[2]});
  const std::int64_t ymin = std::min({Y[0], Y[1], Y[2]}), ymax = std::max({Y[0], Y[1], Y[2]});
  const PixelRect box{static_cast<int>(floor_div(xmin, kSubpixel)),
                      static_cast<int>(floor_div(ymin, kSubpixel)),
                      static_cast<int>(floor_div(xmax, kSubpixel)) + 1,
                      static_cast<int>(floor_div(ymax, kSubpixel)) + 1};
  t.bounds = box.intersect(clip);
  if (t.bounds.empty()) return false;
  // |E_k| = |a_k·(X − X_i) + b_k·(Y − Y_i)|, where |a_k| is at most the extent's height h and
  // |b_k| its width w (in sub-pixels), and the pixel centres above lie less than w + 32 pixels
  // across and h + 2 pixels up or down from vertex i (the extent lies inside the pixel box).
  {
    const std::int64_t w = xmax - xmin, h = ymax - ymin;
    t.compact = h * (w + 32 * kSubpixel) + w * (h + 2 * kSubpixel) < (std::int64_t{1} << 29);
  }
  t.inv_area = 1.0f / static_cast<float>(area);
  t.derivatives = layout.derivatives;
  t.z = Plane::through(v[0]->z, v[1]->z, v[2]->z);
  t.inv_w = Plane::through(v[0]->inv_w, v[1]->inv_w, v[2]->inv_w);
  for (int i = 0; i < N; ++i) {
    const auto u = static_cast<std::size_t>(i);
    switch (layout.modes[u]) {
      case Interpolation::kSmooth:
        t.varyings[u] =
            Plane::through(v[0]->varyings[u] * v[0]->inv_w, v[1]->varyings[u] * v[1]->inv_w,
                           v[2]->varyings[u] * v[2]->inv_w);
        t.perspective[u] = true;
        break;
      case Interpolation::kNoPerspective:
        t.varyings[u] = Plane::through(v[0]->varyings[u], v[1]->varyings[u], v[2]->varyings[u]);
        t.perspective[u] = false;
        break;
      case Interpolation::kFlat:
        t.varyings[u] = {v[provoking]->varyings[u], 0, 0};
        t.perspective[u] = false;
        break;
    }
  }
  return true;
}

}  // namespace facet::pipeline
