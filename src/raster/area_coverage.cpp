// The cell walk and the row sweep of exact area coverage.
#include "facet/raster/area_coverage.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

#include "facet/core/rounding.hpp"

namespace facet::raster {
namespace {

int clamp_to(double v, int hi) {
  return static_cast<int>(std::clamp(v, 0.0, double(hi)));
}

}  // namespace

void AreaRasterizer::fill(const Path& path, FillRule rule, int width, int height,
                          const CoverageRow& row) {
  path.check_finite();
  const Bounds b = path.bounds();
  if (b.empty()) return;
  x0_ = clamp_to(std::floor(b.min.x), width);
  y0_ = clamp_to(std::floor(b.min.y), height);
  const int x1 = clamp_to(std::ceil(b.max.x), width);
  const int y1 = clamp_to(std::ceil(b.max.y), height);
  w_ = x1 - x0_;
  h_ = y1 - y0_;
  if (w_ <= 0 || h_ <= 0) return;
  // The buffers are all zeros between calls: the sweep clears what it reads.
  const std::size_t stride = static_cast<std::size_t>(w_) + 2;
  words_ = (stride + 63) / 64;
  const auto rows = static_cast<std::size_t>(h_);
  if (cells_.size() < stride * rows) cells_.resize(stride * rows, 0.0f);
  if (touched_.size() < words_ * rows) touched_.resize(words_ * rows, 0);
  row_.resize(stride);

  for (const Contour& c : path.contours()) {
    if (c.size() < 3) continue;
    for (std::size_t i = 0; i < c.size(); ++i) add_line(c[i], c[(i + 1) % c.size()]);
  }
  sweep(rule, row);
}

// Walks each row's touched cells in order (found a 64-bit word at a time). Between touched
// cells the running sum, and so the coverage, is constant: those stretches become constant runs
// (skipped where empty); consecutive touched cells become runs with a value per pixel.
void AreaRasterizer::sweep(FillRule rule, const CoverageRow& row) {
  const std::size_t stride = static_cast<std::size_t>(w_) + 2;
  constexpr float kInvisible = 0.5f / 255;
  for (int y = 0; y < h_; ++y) {
    float* cell = &cells_[static_cast<std::size_t>(y) * stride];
    std::uint64_t* bits = &touched_[static_cast<std::size_t>(y) * words_];
    float sum = 0;
    int run_start = 0;       // where the stretch after the last touched cell begins
    int varying_start = -1;  // the first cell of the current run of touched cells
    auto flush_varying = [&](int end) {
      if (varying_start < 0) return;
      const auto first = static_cast<std::size_t>(varying_start);
      row({y0_ + y, x0_ + varying_start, x0_ + end,
           std::span<const float>(row_).subspan(first, static_cast<std::size_t>(end) - first), 0});
      varying_start = -1;
    };
    auto constant = [&](int begin, int end) {
      const float f = fold_coverage(sum, rule);
      if (end > begin && f > kInvisible) row({y0_ + y, x0_ + begin, x0_ + end, {}, f});
    };
    for (std::size_t word = 0; word < words_; ++word) {
      std::uint64_t b = bits[word];
      bits[word] = 0;
      while (b != 0) {
        const int x = static_cast<int>(word * 64) + std::countr_zero(b);
        b &= b - 1;
        const float delta = cell[x];
        cell[x] = 0;
        if (x >= w_) continue;  // the two cells past the region's right side
        if (x != run_start) {
          flush_varying(run_start);
          constant(run_start, x);
        }
        sum += delta;
        if (varying_start < 0) varying_start = x;
        row_[static_cast<std::size_t>(x)] = fold_coverage(sum, rule);
        run_start = x + 1;
      }
    }
    flush_varying(run_start);
    constant(run_start, w_);
  }
}

// Clips a canvas-space edge to the region: rows outside it receive nothing; the parts left of
// it become vertical edges on its left side (they still cover every pixel to their right); the
// parts right of it affect no pixel of the region and are dropped.
void AreaRasterizer::add_line(glm::dvec2 a, glm::dvec2 b) {
  if (a.y == b.y) return;
  const double ylo = y0_, yhi = y0_ + h_;
  const glm::dvec2 d = b - a;
  double t0 = (ylo - a.y) / d.y, t1 = (yhi - a.y) / d.y;
  if (t0 > t1) std::swap(t0, t1);
  t0 = std::max(t0, 0.0);
  t1 = std::min(t1, 1.0);
  if (t0 >= t1) return;
  glm::dvec2 p = a + t0 * d, q = a + t1 * d;
  p.y = std::clamp(p.y, ylo, yhi);
  q.y = std::clamp(q.y, ylo, yhi);

  const double xl = x0_, xr = x0_ + w_;
  // Split at the region's left and right sides.
  double cuts[4] = {0, 1, 1, 1};
  int n = 1;
  for (double side : {xl, xr}) {
    if ((p.x - side) * (q.x - side) < 0) cuts[n++] = (side - p.x) / (q.x - p.x);
  }
  if (n == 3 && cuts[2] < cuts[1]) std::swap(cuts[1], cuts[2]);
  cuts[n] = 1;
  const glm::dvec2 pq = q - p;
  for (int i = 0; i < n; ++i) {
    glm::dvec2 u = p + cuts[i] * pq, v = p + cuts[i + 1] * pq;
    if (i == 0) u = p;
    if (i + 1 == n) v = q;
    const double mid = 0.5 * (u.x + v.x);
    if (mid >= xr) continue;
    if (mid <= xl) {
      u.x = v.x = xl;
    } else {
      u.x = std::clamp(u.x, xl, xr);
      v.x = std::clamp(v.x, xl, xr);
    }
    add_clipped_line({u.x - xl, u.y - ylo}, {v.x - xl, v.y - ylo});
  }
}

void AreaRasterizer::add_clipped_line(glm::dvec2 a, glm::dvec2 b) {
  if (a.y == b.y) return;
  float direction = 1;
  if (a.y > b.y) {
    std::swap(a, b);
    direction = -1;
  }
  const std::size_t stride = static_cast<std::size_t>(w_) + 2;
  const double dxdy = (b.x - a.x) / (b.y - a.y);
  const int row_begin = std::clamp(floor_to_int(a.y), 0, h_ - 1);
  const int row_end = std::clamp(ceil_to_int(b.y), row_begin + 1, h_);
  double x = a.x;
  for (int y = row_begin; y < row_end; ++y) {
    const double ylo = std::max<double>(y, a.y), yhi = std::min<double>(y + 1, b.y);
    if (yhi <= ylo) continue;
    const double x_next = yhi >= b.y ? b.x : a.x + (yhi - a.y) * dxdy;
    const double height = (yhi - ylo) * direction;
    float* cell = &cells_[static_cast<std::size_t>(y) * stride];
    std::uint64_t* bits = &touched_[static_cast<std::size_t>(y) * words_];
    auto deposit = [&](int i, double area, double cover_right) {
      cell[i] += static_cast<float>(area);
      cell[i + 1] += static_cast<float>(cover_right);
      bits[i >> 6] |= std::uint64_t{1} << (i & 63);
      bits[(i + 1) >> 6] |= std::uint64_t{1} << ((i + 1) & 63);
    };
    const double xa = std::clamp(std::min(x, x_next), 0.0, double(w_));
    const double xb = std::clamp(std::max(x, x_next), 0.0, double(w_));
    const int ia = static_cast<int>(xa), ib = ceil_to_int(xb) - 1;
    if (ib <= ia) {
      // Within one cell: the edge's mean x splits its cover between this cell and the next.
      const double f = 0.5 * (xa + xb) - ia;
      deposit(ia, height * (1 - f), height * f);
    } else {
      // Across several cells: each takes the share of the height its x extent spans.
      const double per_x = height / (xb - xa);
      for (int i = ia; i <= ib; ++i) {
        const double lo = std::max<double>(xa, i), hi = std::min<double>(xb, i + 1);
        const double part = (hi - lo) * per_x, f = 0.5 * (lo + hi) - i;
        deposit(i, part * (1 - f), part * f);
      }
    }
    x = x_next;
  }
}

void fill_area_coverage(const Path& path, FillRule rule, int width, int height,
                        const CoverageRow& row) {
  AreaRasterizer rasterizer;
  rasterizer.fill(path, rule, width, height, row);
}

}  // namespace facet::raster
