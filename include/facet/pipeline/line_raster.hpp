// Lines and points.
//
// A line is rasterized by GL's diamond-exit rule in its usual form: along the major axis, one
// fragment for each pixel column (or row) whose centre lies in the half-open span from the first
// endpoint to the second, in the row (column) the line passes through at that centre. So the
// last pixel is left for the next segment of a strip, and the same segment drawn either way
// covers the same pixels except at its ends. Wide lines extend `width` pixels in the minor
// direction, centred on the line. A point of size s covers the pixels whose centres lie in the
// s × s square about it (its right and top edges included, its left and bottom ones not).
//
// Antialiased (smooth) and multisampled lines and points are regions instead (render_state.hpp):
// a line is the rectangle of its width about the segment from one endpoint to the other, a point
// a disc or a square. Without multisampling a fragment's alpha is multiplied by the exact
// fraction of its pixel the region covers; with it, the samples inside the region are covered
// (half-open along the line and across it, so that a strip's segments share no sample).
//
// Varyings are interpolated along the line, perspective-correct for smooth ones; flat ones take
// the provoking vertex's values. A point's fragments all carry its vertex's values, and
// point_coord runs from (0, 0) at the square's top left to (1, 1) at its bottom right.
#pragma once

#include <algorithm>
#include <cmath>

#include "facet/pipeline/fragment_operations.hpp"
#include "facet/pipeline/pixel_coverage.hpp"
#include "facet/pipeline/sample_pattern.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::pipeline {

template <int N>
struct LineSetup {
  WindowVertex<N> a, b;  // flat varyings already copied from the provoking vertex
  std::array<Interpolation, N> modes{};
  int width = 1;             // the aliased line's, in whole pixels
  float region_width = 1;    // a smooth or multisampled line's
  bool region = false;       // rasterized as a rectangle (smooth or multisampled)
  bool derivatives = false;  // fill in the fragments' ddx and ddy
  float depth_offset = 0;
  bool front_facing = true;  // lines of polygons in line mode keep their polygon's facing
  PixelRect bounds;
};

template <int N>
struct PointSetup {
  WindowVertex<N> p;
  float size = 1;
  bool region = false;  // a smooth point (disc) or a multisampled one
  bool disc = false;
  float depth_offset = 0;
  bool front_facing = true;
  PixelRect bounds;
};

// `region`: the line is smooth or multisampled.
template <int N>
bool setup_line(const WindowVertex<N>& a, const WindowVertex<N>& b, int provoking,
                const VaryingLayout<N>& layout, float width, bool region, const PixelRect& clip,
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
  out.derivatives = layout.derivatives;
  for (int i = 0; i < N; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (layout.modes[u] == Interpolation::kFlat) {
      const float v = (provoking == 0 ? a : b).varyings[u];
      out.a.varyings[u] = out.b.varyings[u] = v;
    }
  }
  out.width = std::max(1, static_cast<int>(std::lround(width)));
  out.region = region;
  out.region_width = std::isfinite(width) ? std::max(width, 1.0f / kSubpixel) : 1.0f;
  const double pad = std::max<double>(out.width, out.region_width) / 2.0 + 1;
  const PixelRect box{static_cast<int>(std::floor(std::min(out.a.x, out.b.x) - pad)),
                      static_cast<int>(std::floor(std::min(out.a.y, out.b.y) - pad)),
                      static_cast<int>(std::ceil(std::max(out.a.x, out.b.x) + pad)),
                      static_cast<int>(std::ceil(std::max(out.a.y, out.b.y) + pad))};
  out.bounds = box.intersect(clip);
  return !out.bounds.empty();
}

// `region`: the point is smooth or multisampled; `disc`: its region is a disc, not a square;
// `sprite`: an aliased point sprite, its size not rounded.
template <int N>
bool setup_point(const WindowVertex<N>& p, float size, bool region, bool disc,
                 const PixelRect& clip, PointSetup<N>& out, bool sprite = false) noexcept {
  out.p = p;
  out.p.x = std::round(p.x * kSubpixel) / kSubpixel;
  out.p.y = std::round(p.y * kSubpixel) / kSubpixel;
  out.region = region;
  out.disc = disc;
  if (!std::isfinite(size)) size = 1;
  out.size = region   ? std::max(size, 1.0f / kSubpixel)
             : sprite ? std::max(1.0f, size)
                      : std::max(1.0f, std::round(size));
  const double h = out.size / 2.0;
  // Aliased: the pixels whose centres lie in (x − h, x + h] × (y − h, y + h], which is GL's
  // rule (GL 1.5 §3.3.1: a point of odd size centred on pixel (⌊x⌋, ⌊y⌋), of even size on the
  // pixel corner nearest (x, y)); a region: every pixel it overlaps.
  const PixelRect box = region ? PixelRect{static_cast<int>(std::floor(out.p.x - h)),
                                           static_cast<int>(std::floor(out.p.y - h)),
                                           static_cast<int>(std::floor(out.p.x + h)) + 1,
                                           static_cast<int>(std::floor(out.p.y + h)) + 1}
                               : PixelRect{static_cast<int>(std::floor(out.p.x - h + 0.5)),
                                           static_cast<int>(std::floor(out.p.y - h + 0.5)),
                                           static_cast<int>(std::floor(out.p.x + h + 0.5)),
                                           static_cast<int>(std::floor(out.p.y + h + 0.5))};
  out.bounds = box.intersect(clip);
  return !out.bounds.empty();
}

namespace detail {

// A line's varyings and gl_FragCoord at parameter t along it (0 at a, 1 at b).
template <int N>
void line_values(const LineSetup<N>& l, float t, std::type_identity_t<std::array<float, N>>& v,
                 float& q) noexcept {
  q = l.a.inv_w + (l.b.inv_w - l.a.inv_w) * t;
  for (int k = 0; k < N; ++k) {
    const auto u = static_cast<std::size_t>(k);
    const float va = l.a.varyings[u], vb = l.b.varyings[u];
    if (l.modes[u] == Interpolation::kSmooth)
      v[u] = (va * l.a.inv_w + (vb * l.b.inv_w - va * l.a.inv_w) * t) / q;
    else
      v[u] = va + (vb - va) * t;
  }
}

// Fills in a line fragment at pixel (x, y); t_at(x, y) gives the parameter at a pixel (centre),
// which the derivatives evaluate at the pixel's 2×2 quad.
template <int N, typename TAt>
void line_fragment(const LineSetup<N>& l, int x, int y, float z, TAt&& t_at,
                   Fragment<N>& f) noexcept {
  float q;
  line_values(l, t_at(x, y), f.varyings, q);
  f.frag_coord = {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, z, q};
  if (!l.derivatives) return;
  const int qx = x & ~1, qy = y & ~1;
  std::array<float, N> v00, v10, v01;
  float unused;
  line_values(l, t_at(qx, qy), v00, unused);
  line_values(l, t_at(qx + 1, qy), v10, unused);
  line_values(l, t_at(qx, qy + 1), v01, unused);
  for (std::size_t u = 0; u < static_cast<std::size_t>(N); ++u) {
    f.ddx[u] = v10[u] - v00[u];
    f.ddy[u] = v01[u] - v00[u];
  }
}

// A shader that runs `shader` and multiplies the alpha of what it writes by `coverage`.
template <int N, typename FragmentShader>
struct CoverageShader {
  FragmentShader& shader;
  float coverage;
  bool writes_depth() const noexcept { return pipeline::writes_depth(shader); }
  bool operator()(Fragment<N>& f, FragmentOutput<FragmentShader, N>& out) const {
    if (!shader(f, out)) return false;
    if constexpr (std::is_same_v<FragmentOutput<FragmentShader, N>, glm::vec4>) {
      out.a *= coverage;
    } else {
      for (glm::vec4& c : out) c.a *= coverage;
    }
    return true;
  }
};

// Runs a fragment of a smooth (single-sampled) or multisampled region primitive; `coverage` is
// the fraction of the pixel covered (smooth) and `samples` the covered samples (multisampled).
template <int N, typename FragmentShader, typename Prepare, bool kSingle>
void region_fragment(double coverage, std::uint32_t samples, float z, const RenderState& state,
                     const StencilFace& face, FragmentShader& shader, Fragment<N>& frag,
                     Prepare&& prepare, const PixelTarget<kSingle>& target) {
  if (target.samples > 1 && state.multisample) {
    if (samples != 0) process_covered<N>(samples, z, state, face, shader, frag, prepare, target);
    return;
  }
  if (!(coverage > 0)) return;
  CoverageShader<N, FragmentShader> covered{shader, static_cast<float>(coverage)};
  if (target.samples > 1)  // (multisampling off: every sample)
    return process_covered<N>((1u << target.samples) - 1, z, state, face, covered, frag, prepare,
                              target);
  process_fragment<N>(z, state, face, covered, frag, prepare, target);
}

}  // namespace detail

// The smooth or multisampled line: a rectangle of width w from a to b.
template <int N, typename FragmentShader, bool kSingle>
void rasterize_line_region(const LineSetup<N>& l, const PixelRect& r, const RenderState& state,
                           const FramebufferPlanes& planes, FragmentShader& shader) {
  const glm::dvec2 a{l.a.x, l.a.y}, b{l.b.x, l.b.y};
  const glm::dvec2 d = b - a;
  const double length2 = d.x * d.x + d.y * d.y, length = std::sqrt(length2);
  const glm::dvec2 u = d / length, n{-u.y, u.x};
  const double hw = l.region_width / 2.0;
  const std::array<glm::dvec2, 4> quad{a - n * hw, b - n * hw, b + n * hw, a + n * hw};
  const std::span<const SampleOffset> pattern = sample_pattern(planes.samples);
  auto t_at = [&](int x, int y) {
    const glm::dvec2 c{x + 0.5, y + 0.5};
    const glm::dvec2 p = c - a;
    return static_cast<float>(std::clamp((p.x * d.x + p.y * d.y) / length2, 0.0, 1.0));
  };
  Fragment<N> frag;
  frag.front_facing = l.front_facing;
  const StencilFace& face = l.front_facing ? state.stencil.front : state.stencil.back;
  const auto base = PixelTarget<kSingle>::of(planes);
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      double coverage = 0;
      std::uint32_t samples = 0;
      if (planes.samples > 1 && state.multisample) {
        for (std::size_t i = 0; i < pattern.size(); ++i) {
          const glm::dvec2 p =
              glm::dvec2{x + 0.5 + static_cast<double>(pattern[i].dx) / kSubpixel,
                         y + 0.5 + static_cast<double>(pattern[i].dy) / kSubpixel} -
              a;
          const double along = p.x * u.x + p.y * u.y, across = p.x * n.x + p.y * n.y;
          if (along >= 0 && along < length && across >= -hw && across < hw) samples |= 1u << i;
        }
      } else {
        coverage = quad_pixel_coverage(quad, x, y);
      }
      const float t = t_at(x, y);
      const float z = l.a.z + (l.b.z - l.a.z) * t + l.depth_offset;
      detail::region_fragment<N>(
          coverage, samples, z, state, face, shader, frag,
          [&](Fragment<N>& f) { detail::line_fragment(l, x, y, z, t_at, f); },
          base.at(static_cast<std::size_t>(y) * planes.width + static_cast<std::size_t>(x)));
    }
  }
}

template <int N, typename FragmentShader>
void rasterize_line(const LineSetup<N>& l, const PixelRect& rect, const RenderState& state,
                    Framebuffer& fb, FragmentShader& shader) {
  const PixelRect r = l.bounds.intersect(rect);
  if (r.empty()) return;
  const FramebufferPlanes& planes = fb.planes();
  with_targets(planes, [&](auto single) {
    constexpr bool kSingle = decltype(single)::value;
    if (l.region)
      return rasterize_line_region<N, FragmentShader, kSingle>(l, r, state, planes, shader);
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
    // The parameter depends on the major coordinate alone.
    auto t_at = [&](int x, int y) {
      return static_cast<float>(((x_major ? x : y) + 0.5 - ua) / du);
    };
    Fragment<N> frag;
    frag.front_facing = l.front_facing;
    const StencilFace& face = l.front_facing ? state.stencil.front : state.stencil.back;
    const std::uint32_t all = (1u << planes.samples) - 1;
    const auto base = PixelTarget<kSingle>::of(planes);
    for (int i = first; i <= last; ++i) {
      const double t = (i + 0.5 - ua) / du;
      const double v = va + t * dv;
      // The first of `width` pixels centred on v; where v lies on a pixel boundary, the pixel
      // below it (x-major lines) or left of it (y-major ones): the diamond rule leaves the
      // choice open there, and Mesa's llvmpipe chooses so.
      const int j0 = static_cast<int>(std::ceil(v - l.width / 2.0 + 0.5)) - 1;
      const auto tf = static_cast<float>(t);
      const float z = l.a.z + (l.b.z - l.a.z) * tf + l.depth_offset;
      for (int j = j0; j < j0 + l.width; ++j) {
        const int x = x_major ? i : j, y = x_major ? j : i;
        if (x < r.x0 || x >= r.x1 || y < r.y0 || y >= r.y1) continue;
        process_covered<N>(
            all, z, state, face, shader, frag,
            [&](Fragment<N>& f) { detail::line_fragment(l, x, y, z, t_at, f); },
            base.at(static_cast<std::size_t>(y) * planes.width + static_cast<std::size_t>(x)));
      }
    }
  });
}

template <int N, typename FragmentShader>
void rasterize_point(const PointSetup<N>& p, const PixelRect& rect, const RenderState& state,
                     Framebuffer& fb, FragmentShader& shader) {
  const PixelRect r = p.bounds.intersect(rect);
  if (r.empty()) return;
  const FramebufferPlanes& planes = fb.planes();
  const std::span<const SampleOffset> pattern = sample_pattern(planes.samples);
  const glm::dvec2 centre{p.p.x, p.p.y};
  const double h = p.size / 2.0;
  Fragment<N> frag;
  frag.front_facing = p.front_facing;
  const StencilFace& face = p.front_facing ? state.stencil.front : state.stencil.back;
  const float z = p.p.z + p.depth_offset;
  const std::uint32_t all = (1u << planes.samples) - 1;
  with_targets(planes, [&](auto single) {
    constexpr bool kSingle = decltype(single)::value;
    const auto base = PixelTarget<kSingle>::of(planes);
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        auto prepare = [&](Fragment<N>& f) {
          f.varyings = p.p.varyings;
          f.frag_coord = {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, z, p.p.inv_w};
          f.point_coord = {0.5f + static_cast<float>((x + 0.5 - p.p.x) / p.size),
                           0.5f - static_cast<float>((y + 0.5 - p.p.y) / p.size)};
        };
        const PixelTarget<kSingle> target =
            base.at(static_cast<std::size_t>(y) * planes.width + static_cast<std::size_t>(x));
        if (!p.region) {
          process_covered<N>(all, z, state, face, shader, frag, prepare, target);
          continue;
        }
        double coverage = 0;
        std::uint32_t samples = 0;
        if (planes.samples > 1 && state.multisample) {
          for (std::size_t i = 0; i < pattern.size(); ++i) {
            const double sx = x + 0.5 + static_cast<double>(pattern[i].dx) / kSubpixel - centre.x;
            const double sy = y + 0.5 + static_cast<double>(pattern[i].dy) / kSubpixel - centre.y;
            const bool inside =
                p.disc ? sx * sx + sy * sy < h * h : sx >= -h && sx < h && sy >= -h && sy < h;
            if (inside) samples |= 1u << i;
          }
        } else {
          coverage = disc_pixel_coverage(centre, h, x, y);  // single-sampled regions are smooth
        }
        detail::region_fragment<N>(coverage, samples, z, state, face, shader, frag, prepare,
                                   target);
      }
    }
  });
}

}  // namespace facet::pipeline
