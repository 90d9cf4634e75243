// Clipping in homogeneous clip space, before the perspective division: points, lines and convex
// polygons against the view volume −w ≤ x, y, z ≤ w and w ≥ ε, and up to eight more planes
// (GL's user clip planes), with every vertex attribute interpolated. This is the clipper of the 3D
// pipeline, so it is header-only, allocation-free (a fixed-capacity polygon) and noexcept.
//
// Interpolating in clip space is exact for attributes that vary linearly in eye space: the
// projective division has not happened yet, so the clipped vertices' attributes need no
// perspective correction.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace facet::clip {

// 6-bit outcodes: one bit per plane of the view volume, set when the point is outside it.
enum ClipPlaneBit : std::uint8_t {
  kClipLeft = 1,    // x < −w
  kClipRight = 2,   // x > w
  kClipBottom = 4,  // y < −w
  kClipTop = 8,     // y > w
  kClipNear = 16,   // z < −w
  kClipFar = 32,    // z > w
  kClipAllPlanes = 63,
};

// The smallest w a clipped vertex keeps (the "w > ε" plane): it keeps the division finite for
// primitives behind the eye that no other plane removes, as when the near plane is disabled.
inline constexpr double kMinClipW = 1e-6;

// Signed distance-like value of `p` from plane `i` (0..5 as in ClipPlaneBit, 6 = the w plane):
// ≥ 0 is inside.
template <typename Vec4>
constexpr auto plane_distance(const Vec4& p, int i) noexcept {
  using T = std::remove_cvref_t<decltype(p.w)>;
  switch (i) {
    case 0:
      return p.x + p.w;
    case 1:
      return p.w - p.x;
    case 2:
      return p.y + p.w;
    case 3:
      return p.w - p.y;
    case 4:
      return p.z + p.w;
    case 5:
      return p.w - p.z;
    default:
      return p.w - static_cast<T>(kMinClipW);
  }
}

template <typename Vec4>
constexpr std::uint8_t clip_outcode(const Vec4& p) noexcept {
  std::uint8_t code = 0;
  for (int i = 0; i < 6; ++i) {
    if (plane_distance(p, i) < 0) code = static_cast<std::uint8_t>(code | (1u << i));
  }
  return code;
}

// Planes beyond the view volume's, as clip-space coefficients: p is inside plane (a, b, c, d)
// when a·x + b·y + c·z + d·w ≥ 0 (GL's user clip planes, carried from eye space by the inverse
// projection). They are planes 7 on in the functions below. A plane may instead take each
// vertex's own distance from it (GLSL's gl_ClipDistance, or a plane against gl_ClipVertex):
// varying `varying[i]` of the vertex, where that is not −1 — linear across a primitive as a
// plane's distance is, so that clipping interpolates it like one.
struct UserPlanes {
  static constexpr int kMax = 8;
  std::array<std::array<double, 4>, kMax> planes{};
  std::array<int, kMax> varying = {-1, -1, -1, -1, -1, -1, -1, -1};
  int count = 0;

  template <typename Vec4>
  double distance(const Vec4& p, int i) const noexcept {
    const auto& c = planes[static_cast<std::size_t>(i)];
    return c[0] * static_cast<double>(p.x) + c[1] * static_cast<double>(p.y) +
           c[2] * static_cast<double>(p.z) + c[3] * static_cast<double>(p.w);
  }
  // Plane i's distance of vertex v at clip-space position p.
  template <typename Vertex, typename Vec4>
  double distance(const Vertex& v, const Vec4& p, int i) const noexcept {
    if constexpr (requires { v.varyings.size(); }) {
      const auto k = static_cast<std::size_t>(varying[static_cast<std::size_t>(i)]);
      if (k < v.varyings.size()) return static_cast<double>(v.varyings[k]);  // (−1: none)
    }
    return distance(p, i);
  }
  // Bit i set when vertex v at p is outside user plane i.
  template <typename Vertex, typename Vec4>
  std::uint16_t outcode(const Vertex& v, const Vec4& p) const noexcept {
    std::uint16_t code = 0;
    for (int i = 0; i < count; ++i)
      if (distance(v, p, i) < 0) code = static_cast<std::uint16_t>(code | (1u << i));
    return code;
  }
  // The same for a point alone (planes of coefficients only).
  template <typename Vec4>
  std::uint16_t outcode(const Vec4& p) const noexcept {
    return outcode(p, p);
  }
};

// Plane i of the view volume (0–6) or, from 7 on, of `user`, for vertex v at position p.
template <typename Vertex, typename Vec4>
double plane_distance(const Vertex& v, const Vec4& p, int i, const UserPlanes& user) noexcept {
  return i < 7 ? static_cast<double>(plane_distance(p, i)) : user.distance(v, p, i - 7);
}

// A point is drawn if it is inside every enabled plane and has w ≥ ε.
template <typename Vec4>
constexpr bool clip_point_visible(const Vec4& p, std::uint8_t planes = kClipAllPlanes) noexcept {
  return (clip_outcode(p) & planes) == 0 && plane_distance(p, 6) >= 0;
}

// A convex polygon of at most Capacity vertices. A triangle clipped by 7 planes gains at most
// one vertex per plane, so Capacity = 10 suffices for triangles (18 with eight user planes).
//
// edge[k] is the edge flag of the edge from vertex k to vertex k + 1 (GL's glEdgeFlag: whether
// it lies on the boundary of the primitive the polygon came from, so that polygon line and point
// modes draw it). Clipping keeps the flag of every edge it shortens and gives the edges it
// creates along a clipping plane no flag.
template <typename Vertex, std::size_t Capacity>
struct ClipPolygon {
  std::array<Vertex, Capacity> vertices;
  std::array<bool, Capacity> edge{};
  int count = 0;

  void push(const Vertex& v, bool edge_flag = true) noexcept {
    edge[static_cast<std::size_t>(count)] = edge_flag;
    vertices[static_cast<std::size_t>(count++)] = v;
  }
};

// Clips the line a–b in place. `lerp(a, b, t)` returns the vertex at a + t·(b − a) with every
// attribute interpolated; `position(v)` returns its clip-space position. Returns false when
// nothing is visible. Both ends are computed from the original ones (Liang–Barsky in 4D).
template <typename Vertex, typename Position, typename Lerp>
bool clip_line(Vertex& a, Vertex& b, std::uint8_t planes, Position&& position, Lerp&& lerp,
               const UserPlanes& user = {}) noexcept {
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 7 + user.count; ++i) {
    if (i < 6 && !(planes & (1u << i))) continue;
    const double da = plane_distance(a, position(a), i, user);
    const double db = plane_distance(b, position(b), i, user);
    if (da < 0 && db < 0) return false;
    if (da < 0) t0 = std::max(t0, da / (da - db));
    if (db < 0) t1 = std::min(t1, da / (da - db));
    if (t0 > t1) return false;
  }
  const Vertex a0 = a;
  if (t0 > 0) a = lerp(a0, b, t0);
  if (t1 < 1) b = lerp(a0, b, t1);
  return true;
}

// Clips a convex polygon in place against the enabled planes, the w plane and the user planes
// (Sutherland–Hodgman in four dimensions), with `scratch` as the second buffer. Returns the
// number of vertices left (0, or at least 3). Planes that no vertex is outside of are skipped.
template <typename Vertex, std::size_t Capacity, typename Position, typename Lerp>
int clip_polygon(ClipPolygon<Vertex, Capacity>& poly, ClipPolygon<Vertex, Capacity>& scratch,
                 std::uint8_t planes, Position&& position, Lerp&& lerp,
                 const UserPlanes& user = {}) noexcept {
  ClipPolygon<Vertex, Capacity>* in = &poly;
  ClipPolygon<Vertex, Capacity>* out = &scratch;
  for (int i = 0; i < 7 + user.count && in->count > 0; ++i) {
    if (i < 6 && !(planes & (1u << i))) continue;
    bool any_outside = false;
    for (int k = 0; k < in->count && !any_outside; ++k) {
      const Vertex& v = in->vertices[static_cast<std::size_t>(k)];
      any_outside = plane_distance(v, position(v), i, user) < 0;
    }
    if (!any_outside) continue;
    out->count = 0;
    for (int k = 0; k < in->count; ++k) {
      const int ks = (k + in->count - 1) % in->count;
      const Vertex& s = in->vertices[static_cast<std::size_t>(ks)];
      const Vertex& p = in->vertices[static_cast<std::size_t>(k)];
      const double ds = plane_distance(s, position(s), i, user);
      const double dp = plane_distance(p, position(p), i, user);
      // Always interpolate from the inside vertex towards the outside one, so that the shared
      // edge of two neighbouring triangles yields bit-identical new vertices.
      if (dp >= 0) {
        // Entering: the new vertex starts what is left of edge s → p.
        if (ds < 0 && out->count < int(Capacity))
          out->push(lerp(p, s, dp / (dp - ds)), in->edge[static_cast<std::size_t>(ks)]);
        if (out->count < int(Capacity)) out->push(p, in->edge[static_cast<std::size_t>(k)]);
      } else if (ds >= 0 && out->count < int(Capacity)) {
        // Leaving: the new vertex starts an edge along the plane.
        out->push(lerp(s, p, ds / (ds - dp)), false);
      }
    }
    std::swap(in, out);
  }
  if (in != &poly) poly = *in;
  if (poly.count < 3) poly.count = 0;
  return poly.count;
}

}  // namespace facet::clip
