// The cell walk and the row sweep of exact area coverage.
#include "facet/raster/area_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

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
  // The buffer is all zeros between calls: the sweep clears what it reads.
  const std::size_t stride = static_cast<std::size_t>(w_) + 2;
  if (cells_.size() < stride * static_cast<std::size_t>(h_)) {
    cells_.resize(stride * static_cast<std::size_t>(h_), 0.0f);
  }
  row_.resize(static_cast<std::size_t>(w_));

  for (const Contour& c : path.contours()) {
    if (c.size() < 3) continue;
    for (std::size_t i = 0; i < c.size(); ++i) add_line(c[i], c[(i + 1) % c.size()]);
  }

  for (int y = 0; y < h_; ++y) {
    float* cell = &cells_[static_cast<std::size_t>(y) * stride];
    float sum = 0;
    int first = w_, last = -1;
    for (int x = 0; x < w_; ++x) {
      sum += cell[x];
      cell[x] = 0;
      const float f = fold_coverage(sum, rule);
      row_[static_cast<std::size_t>(x)] = f;
      if (f > 0) {
        first = std::min(first, x);
        last = x;
      }
    }
    cell[w_] = cell[w_ + 1] = 0;
    if (last >= first) {
      row(y0_ + y, x0_ + first,
          std::span<const float>(row_).subspan(static_cast<std::size_t>(first),
                                               static_cast<std::size_t>(last - first + 1)));
    }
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
  const int row_begin = std::clamp(static_cast<int>(std::floor(a.y)), 0, h_ - 1);
  const int row_end = std::clamp(static_cast<int>(std::ceil(b.y)), row_begin + 1, h_);
  double x = a.x;
  for (int y = row_begin; y < row_end; ++y) {
    const double ylo = std::max<double>(y, a.y), yhi = std::min<double>(y + 1, b.y);
    if (yhi <= ylo) continue;
    const double x_next = yhi >= b.y ? b.x : a.x + (yhi - a.y) * dxdy;
    const double height = (yhi - ylo) * direction;
    float* cell = &cells_[static_cast<std::size_t>(y) * stride];
    const double xa = std::clamp(std::min(x, x_next), 0.0, double(w_));
    const double xb = std::clamp(std::max(x, x_next), 0.0, double(w_));
    const int ia = static_cast<int>(xa), ib = static_cast<int>(std::ceil(xb)) - 1;
    if (ib <= ia) {
      // Within one cell: the edge's mean x splits its cover between this cell and the next.
      const double f = 0.5 * (xa + xb) - ia;
      cell[ia] += static_cast<float>(height * (1 - f));
      cell[ia + 1] += static_cast<float>(height * f);
    } else {
      // Across several cells: each takes the share of the height its x extent spans.
      const double per_x = height / (xb - xa);
      for (int i = ia; i <= ib; ++i) {
        const double lo = std::max<double>(xa, i), hi = std::min<double>(xb, i + 1);
        const double part = (hi - lo) * per_x, f = 0.5 * (lo + hi) - i;
        cell[i] += static_cast<float>(part * (1 - f));
        cell[i + 1] += static_cast<float>(part * f);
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
