// Lines and points.
//
// A line is rasterized by GL's diamond-exit rule in its usual form: along the major axis, one
// fragment for each pixel column (or row) whose centre lies in the half-open span from the first
// endpoint to the second, in the row (column) the line passes through at that centre. So the
// last pixel is left for the next segment of a strip, and the same segment drawn either way
// covers the same pixels except at its ends. Wide lines extend `width` pixels in the minor
// direction, centred on the line. A point of size s covers the pixels whose centres lie in the
// s × s square about it.
//
// Varyings are interpolated along the line, perspective-correct for smooth ones; flat ones take
// the provoking vertex's values. A point's fragments all carry its vertex's values, and
// point_coord runs from (0, 0) at the square's top left to (1, 1) at its bottom right.
#pragma once

#include <algorithm>
#include <cmath>

#include "facet/pipeline/fragment_operations.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

template <int N>
struct LineSetup {
  WindowVertex<N> a, b;  // flat varyings already copied from the provoking vertex
  std::array<Interpolation, N> modes{};
  int width = 1;
  float depth_offset = 0;
  bool front_facing = true;  // lines of polygons in line mode keep their polygon's facing
  PixelRect bounds;
};

template <int N>
struct PointSetup {
  WindowVertex<N> p;
  float size = 1;
  float depth_offset = 0;
  bool front_facing = true;
  PixelRect bounds;
};

template <int N>
bool setup_line(const WindowVertex<N>& a, const WindowVertex<N>& b, int provoking,
                const VaryingLayout<N>& layout, float width, const PixelRect& clip,
                LineSetup<N>& out) noexcept {
  // Endpoints snap to the 1/256-pixel grid of triangle setup, so that an endpoint meant to lie
  // on a pixel centre does so despite rounding in the transforms.
  out.a = a;
  out.b = b;
  for (WindowVertex<N>* v : {&out.a, &out.b}) {
    v->x = std::round(v->x * kSubpixel) / kSubpixel;
    v->y = std::round(v->y * kSubpixel) / kSubpixel;
  }
  if (out.a.x == out.b.x && out.a.y == out.b.y) return false;
  out.modes = layout.modes;
  for (int i = 0; i < N; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (layout.modes[u] == Interpolation::kFlat) {
      const float v = (provoking == 0 ? a : b).varyings[u];
      out.a.varyings[u] = out.b.varyings[u] = v;
    }
  }
  out.width = std::max(1, static_cast<int>(std::lround(width)));
  const double pad = out.width / 2.0 + 1;
  const PixelRect box{static_cast<int>(std::floor(std::min(out.a.x, out.b.x) - pad)),
                      static_cast<int>(std::floor(std::min(out.a.y, out.b.y) - pad)),
                      static_cast<int>(std::ceil(std::max(out.a.x, out.b.x) + pad)),
                      static_cast<int>(std::ceil(std::max(out.a.y, out.b.y) + pad))};
  out.bounds = box.intersect(clip);
  return !out.bounds.empty();
}

template <int N>
bool setup_point(const WindowVertex<N>& p, float size, const PixelRect& clip,
                 PointSetup<N>& out) noexcept {
  out.p = p;
  out.p.x = std::round(p.x * kSubpixel) / kSubpixel;
  out.p.y = std::round(p.y * kSubpixel) / kSubpixel;
  out.size = std::max(1.0f, std::round(size));
  const double h = out.size / 2.0;
  // Pixels whose centres lie in [x − h, x + h) × [y − h, y + h).
  const PixelRect box{
      static_cast<int>(std::ceil(p.x - h - 0.5)), static_cast<int>(std::ceil(p.y - h - 0.5)),
      static_cast<int>(std::ceil(p.x + h - 0.5)), static_cast<int>(std::ceil(p.y + h - 0.5))};
  out.bounds = box.intersect(clip);
  return !out.bounds.empty();
}

template <int N, typename FragmentShader>
void rasterize_line(const LineSetup<N>& l, const PixelRect& rect, const RenderState& state,
                    Framebuffer& fb, FragmentShader& shader) {
  const PixelRect r = l.bounds.intersect(rect);
  if (r.empty()) return;
  const double dx = l.b.x - l.a.x, dy = l.b.y - l.a.y;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const double ua = x_major ? l.a.x : l.a.y, ub = x_major ? l.b.x : l.b.y;
  const double va = x_major ? l.a.y : l.a.x, du = ub - ua, dv = (x_major ? dy : dx);
  // Pixel centres c = i + ½ in [ua, ub) (or (ub, ua] going the other way).
  int first, last;
  if (du > 0) {
    first = static_cast<int>(std::ceil(ua - 0.5));
    last = static_cast<int>(std::ceil(ub - 0.5)) - 1;
  } else {
    first = static_cast<int>(std::floor(ub - 0.5)) + 1;
    last = static_cast<int>(std::floor(ua - 0.5));
  }
  const int lo = x_major ? r.x0 : r.y0, hi = (x_major ? r.x1 : r.y1) - 1;
  first = std::max(first, lo);
  last = std::min(last, hi);
  Fragment<N> frag;
  frag.front_facing = l.front_facing;
  const StencilFace& face = l.front_facing ? state.stencil.front : state.stencil.back;
  for (int i = first; i <= last; ++i) {
    const double t = (i + 0.5 - ua) / du;
    const double v = va + t * dv;
    const int j0 = static_cast<int>(std::floor(v - l.width / 2.0 + 0.5));
    const auto tf = static_cast<float>(t);
    const float z = l.a.z + (l.b.z - l.a.z) * tf + l.depth_offset;
    for (int j = j0; j < j0 + l.width; ++j) {
      const int x = x_major ? i : j, y = x_major ? j : i;
      if (x < r.x0 || x >= r.x1 || y < r.y0 || y >= r.y1) continue;
      process_pixel<N>(fb, x, y, z, state, face, shader, frag, [&](Fragment<N>& f) {
        const float q = l.a.inv_w + (l.b.inv_w - l.a.inv_w) * tf;
        for (int k = 0; k < N; ++k) {
          const auto u = static_cast<std::size_t>(k);
          const float va_ = l.a.varyings[u], vb_ = l.b.varyings[u];
          if (l.modes[u] == Interpolation::kSmooth) {
            f.varyings[u] = (va_ * l.a.inv_w + (vb_ * l.b.inv_w - va_ * l.a.inv_w) * tf) / q;
          } else {
            f.varyings[u] = va_ + (vb_ - va_) * tf;
          }
        }
        f.frag_coord = {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, z, q};
      });
    }
  }
}

template <int N, typename FragmentShader>
void rasterize_point(const PointSetup<N>& p, const PixelRect& rect, const RenderState& state,
                     Framebuffer& fb, FragmentShader& shader) {
  const PixelRect r = p.bounds.intersect(rect);
  Fragment<N> frag;
  frag.front_facing = p.front_facing;
  const StencilFace& face = p.front_facing ? state.stencil.front : state.stencil.back;
  const float z = p.p.z + p.depth_offset;
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      process_pixel<N>(fb, x, y, z, state, face, shader, frag, [&](Fragment<N>& f) {
        f.varyings = p.p.varyings;
        f.frag_coord = {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, z, p.p.inv_w};
        f.point_coord = {0.5f + static_cast<float>((x + 0.5 - p.p.x) / p.size),
                         0.5f - static_cast<float>((y + 0.5 - p.p.y) / p.size)};
      });
    }
  }
}

}  // namespace facet::pipeline
