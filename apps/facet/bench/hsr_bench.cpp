// Timing the hidden-surface methods (hsr_bench.hpp).
#include "bench/hsr_bench.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "facet/core/error.hpp"
#include "facet/core/timing.hpp"
#include "facet/raster/bitmap_font.hpp"
#include "facet/raster/canvas.hpp"

namespace facet::bench {

hsr::HsrScene hsr_workload(int count, int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  // A random triangle of legs up to L covers about 0.2·L² on average: three layers over the
  // window.
  const double leg = std::sqrt(3.0 * width * height / (0.2 * count));
  std::uniform_real_distribution<double> x(0, width), y(0, height), z(0.05, 0.95),
      d(-leg / 2, leg / 2), tilt(-0.01, 0.01), shade(0.15, 1);
  hsr::HsrScene s{width, height, {0, 0, 0, 1}, {}};
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 c(x(rng), y(rng), z(rng));
    const glm::dvec4 color(shade(rng), shade(rng), shade(rng), 1);
    hsr::ScreenTriangle t;
    for (int k = 0; k < 3; ++k) {
      t.window[static_cast<std::size_t>(k)] = c + glm::dvec3(d(rng), d(rng), tilt(rng));
      t.color[static_cast<std::size_t>(k)] = color;
    }
    s.triangles.push_back(t);
  }
  return s;
}

HsrTimings time_hsr(const std::vector<int>& counts, const std::vector<hsr::HsrMethod>& methods,
                    int width, int height, int repeats, double budget_seconds) {
  HsrTimings t{counts, methods, std::vector<std::vector<std::optional<double>>>(methods.size())};
  std::vector<bool> over(methods.size(), false);
  for (int n : counts) {
    const hsr::HsrScene scene = hsr_workload(n, width, height);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (over[m]) {
        t.seconds[m].push_back(std::nullopt);
        continue;
      }
      double best = 1e300;
      for (int r = 0; r < repeats; ++r) {
        const double s =
            seconds_of([&] { const ImageRgba8 image = hsr::render_hsr(scene, methods[m]); });
        best = std::min(best, s);
        if (s > budget_seconds) break;
      }
      t.seconds[m].push_back(best);
      over[m] = best > budget_seconds;
    }
  }
  return t;
}

std::optional<double> growth_exponent(const std::vector<int>& counts,
                                      const std::vector<std::optional<double>>& seconds) {
  std::vector<double> lx, ly;
  for (std::size_t c = 0; c < counts.size() && c < seconds.size(); ++c) {
    if (c == 0 || !seconds[c] || *seconds[c] <= 0) continue;
    lx.push_back(std::log(counts[c]));
    ly.push_back(std::log(*seconds[c]));
  }
  if (lx.size() < 2) return std::nullopt;
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < lx.size(); ++k) {
    mx += lx[k];
    my += ly[k];
  }
  mx /= static_cast<double>(lx.size());
  my /= static_cast<double>(ly.size());
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < lx.size(); ++k) {
    sxy += (lx[k] - mx) * (ly[k] - my);
    sxx += (lx[k] - mx) * (lx[k] - mx);
  }
  return sxy / sxx;
}

namespace {

// 10 s, 1 s, 100 ms, …, 1 ms, 100 us.
std::string duration_label(double s) {
  if (s >= 1) return str_cat(std::llround(s), " s");
  if (s >= 1e-3) return str_cat(std::llround(s * 1e3), " ms");
  return str_cat(std::llround(s * 1e6), " us");
}

}  // namespace

ImageRgba8 hsr_chart(const HsrTimings& t, int width, int height) {
  ImageRgba8 image(width, height, Rgba8{255, 255, 255, 255});
  raster::Canvas c(image.view());
  const raster::Font& font = raster::BitmapFont::builtin();
  raster::TextStyle text;
  text.height = 10;
  // The plot area and its log ranges, whole decades around the data.
  const double left = 80, right = width - 240, bottom = 60, top = height - 40;
  double t0 = 1e300, t1 = 0;
  for (const auto& row : t.seconds)
    for (const auto& s : row)
      if (s) {
        t0 = std::min(t0, *s);
        t1 = std::max(t1, *s);
      }
  if (t1 == 0) return image;
  const double ly0 = std::floor(std::log10(t0)), ly1 = std::ceil(std::log10(t1)) + (t0 == t1);
  const double lx0 = std::floor(std::log10(t.counts.front())),
               lx1 = std::ceil(std::log10(t.counts.back()));
  const auto px = [&](double n) {
    return left + (std::log10(n) - lx0) / std::max(1e-9, lx1 - lx0) * (right - left);
  };
  const auto py = [&](double s) {
    return bottom + (std::log10(s) - ly0) / std::max(1e-9, ly1 - ly0) * (top - bottom);
  };
  c.set_color({200, 200, 200, 255});
  for (double e = lx0; e <= lx1; ++e)
    c.line({px(std::pow(10, e)), bottom}, {px(std::pow(10, e)), top});
  for (double e = ly0; e <= ly1; ++e)
    c.line({left, py(std::pow(10, e))}, {right, py(std::pow(10, e))});
  c.set_color({0, 0, 0, 255});
  c.line({left, bottom}, {right, bottom});
  c.line({left, bottom}, {left, top});
  for (double e = lx0; e <= lx1; ++e) {
    raster::TextStyle centred = text;
    centred.horizontal = raster::HorizontalAlign::kCentre;
    c.text(font, str_cat(static_cast<long long>(std::llround(std::pow(10, e)))),
           {px(std::pow(10, e)), bottom - 18}, centred);
  }
  for (double e = ly0; e <= ly1; ++e) {
    raster::TextStyle r = text;
    r.horizontal = raster::HorizontalAlign::kRight;
    const double s = std::pow(10, e);
    c.text(font, duration_label(s), {left - 8, py(s) - 4}, r);
  }
  raster::TextStyle title = text;
  title.height = 12;
  c.text(font, "hidden-surface removal: seconds per frame against polygons", {left, top + 16},
         title);
  c.text(font, "polygons", {(left + right) / 2 - 30, bottom - 40}, text);
  static constexpr Rgba8 kColors[] = {{31, 95, 191, 255},  {191, 63, 31, 255},  {47, 143, 47, 255},
                                      {127, 63, 191, 255}, {208, 128, 32, 255}, {31, 143, 143, 255},
                                      {191, 31, 127, 255}};
  c.set_antialias(true);
  c.set_line_width(2);
  for (std::size_t m = 0; m < t.methods.size(); ++m) {
    const Rgba8 color = kColors[m % 7];
    c.set_color(color);
    std::vector<glm::dvec2> line;
    for (std::size_t k = 0; k < t.counts.size(); ++k)
      if (t.seconds[m][k]) line.push_back({px(t.counts[k]), py(*t.seconds[m][k])});
    if (line.size() > 1) c.polyline(line, raster::LineMode::kLineStrip);
    for (const glm::dvec2& p : line)
      c.filled_circle({static_cast<int>(p.x), static_cast<int>(p.y)}, 3);
    const double ly = top - 20 - 18.0 * static_cast<double>(m);
    c.line({right + 15, ly + 4}, {right + 40, ly + 4});
    c.set_color({0, 0, 0, 255});
    std::string label(hsr::to_string(t.methods[m]));
    if (const auto k = growth_exponent(t.counts, t.seconds[m])) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, " (n^%.2f)", *k);
      label += buffer;
    }
    c.text(font, label, {right + 46, ly}, text);
  }
  return image;
}

}  // namespace facet::bench
