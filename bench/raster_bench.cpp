// Scan-conversion throughput: Bresenham pixels per second, polygon fill spans, the seed fills of
// a 4096×4096 region, and Facet's canvas side by side with Cairo on the same fills at 1920×1080
// (a 100-point star, and 10,000 small random polygons), with and without antialiasing.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <benchmark/benchmark.h>

#include "facet/core/image.hpp"
#include "facet/core/timing.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/canvas.hpp"
#include "facet/raster/midpoint_circle.hpp"
#include "facet/raster/polygon_fill.hpp"
#include "facet/raster/seed_fill.hpp"
#include "reference/cairo_reference.hpp"

namespace facet::raster {
namespace {

void BM_BresenhamPixels(benchmark::State& state) {
  ImageGray8 image(1920, 1080);
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> x(0, 1919), y(0, 1079);
  std::vector<glm::ivec4> lines(1024);
  for (auto& l : lines) l = {x(rng), y(rng), x(rng), y(rng)};
  std::int64_t pixels = 0;
  for (auto _ : state) {
    for (const auto& l : lines) {
      bresenham_line(l.x, l.y, l.z, l.w, [&](int px, int py) { image(px, py) = 255; });
      pixels += std::max(std::abs(l.z - l.x), std::abs(l.w - l.y)) + 1;
    }
    benchmark::DoNotOptimize(image.data());
  }
  state.SetItemsProcessed(pixels);
}
BENCHMARK(BM_BresenhamPixels);

void BM_MidpointCircle(benchmark::State& state) {
  ImageGray8 image(1024, 1024);
  std::int64_t pixels = 0;
  for (auto _ : state) {
    circle(CircleAlgorithm::kMidpoint, 512, 512, 500, [&](int px, int py) {
      image(px, py) = 255;
      ++pixels;
    });
  }
  state.SetItemsProcessed(pixels);
}
BENCHMARK(BM_MidpointCircle);

// A 100-point star at 1920×1080, filled without antialiasing.
void BM_FillStar100(benchmark::State& state) {
  std::vector<glm::dvec2> star;
  for (int i = 0; i < 100; ++i) {
    const double a = 2 * std::numbers::pi * i / 100, r = i % 2 ? 200 : 520;
    star.push_back({960 + r * std::cos(a), 540 + r * std::sin(a)});
  }
  ImageGray8 image(1920, 1080);
  for (auto _ : state) {
    fill_polygon(star, FillRule::kNonZero, 1920, 1080, [&](const Span& s) {
      std::fill(image.row(s.y).begin() + s.x_begin, image.row(s.y).begin() + s.x_end, 255);
    });
    benchmark::DoNotOptimize(image.data());
  }
}
BENCHMARK(BM_FillStar100)->Unit(benchmark::kMicrosecond);

void BM_FloodFill4096(benchmark::State& state) {
  ImageGray8 image(4096, 4096);
  std::uint8_t color = 0;
  for (auto _ : state) {
    color = static_cast<std::uint8_t>(color + 1);
    if (state.range(0) == 0) {
      benchmark::DoNotOptimize(span_flood_fill(image.view(), 100, 100, color));
    } else {
      benchmark::DoNotOptimize(flood_fill(image.view(), 100, 100, color, Connectivity::kFour));
    }
  }
  state.SetItemsProcessed(state.iterations() * 4096LL * 4096);
}
BENCHMARK(BM_FloodFill4096)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The shared workloads of the Facet/Cairo comparison.
std::vector<Path> star_workload() {
  std::vector<glm::dvec2> star;
  for (int i = 0; i < 100; ++i) {
    const double a = 2 * std::numbers::pi * i / 100, r = i % 2 ? 200 : 520;
    star.push_back({960 + r * std::cos(a), 540 + r * std::sin(a)});
  }
  return {Path(star)};
}

std::vector<Path> small_polygons_workload() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, 1), radius(3, 12);
  std::vector<Path> polygons;
  for (int i = 0; i < 10000; ++i) {
    const glm::dvec2 c{u(rng) * 1920, u(rng) * 1080};
    std::vector<glm::dvec2> p;
    const int n = 3 + static_cast<int>(u(rng) * 4);  // 3 to 6 vertices, in angular order
    for (int k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * (k + 0.8 * u(rng)) / n;
      p.push_back(c + radius(rng) * glm::dvec2(std::cos(a), std::sin(a)));
    }
    polygons.emplace_back(p);
  }
  return polygons;
}

const Rgba8 kBenchInk{240, 180, 40, 255};

// Facet's canvas and Cairo on the same workload, alternating within every iteration so that
// both see the same machine state; the counters give each one's time per pass and the ratio
// (speedup > 1: Facet is faster). Args: workload (0 star, 1 small polygons), antialiasing.
void BM_FacetVsCairoFill(benchmark::State& state) {
  const auto shapes = state.range(0) == 0 ? star_workload() : small_polygons_workload();
  const bool antialias = state.range(1) == 1;
  ImageRgba8 image(1920, 1080, Rgba8{0, 0, 0, 255});
  Canvas canvas(image.view());
  canvas.set_color(kBenchInk);
  canvas.set_antialias(antialias);
  reference::CairoCanvas cairo(1920, 1080, Rgba8{0, 0, 0, 255});
  cairo.set_color(kBenchInk);
  cairo.set_antialias(antialias);
  double facet_seconds = 0, cairo_seconds = 0;
  for (auto _ : state) {
    const double facet_pass = seconds_of([&] {
      for (const Path& p : shapes) canvas.fill(p, FillRule::kNonZero);
      benchmark::DoNotOptimize(image.data());
    });
    cairo_seconds += seconds_of([&] {
      for (const Path& p : shapes) cairo.fill(p, FillRule::kNonZero);
      cairo.flush();
    });
    facet_seconds += facet_pass;
    state.SetIterationTime(facet_pass);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["facet_us"] = 1e6 * facet_seconds / n;
  state.counters["cairo_us"] = 1e6 * cairo_seconds / n;
  state.counters["speedup"] = cairo_seconds / facet_seconds;
}
BENCHMARK(BM_FacetVsCairoFill)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"small", "aa"})
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace facet::raster
