// Scan-conversion throughput: Bresenham pixels per second, polygon fill spans, and the seed
// fills of a 4096×4096 region.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <benchmark/benchmark.h>

#include "facet/core/image.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/midpoint_circle.hpp"
#include "facet/raster/polygon_fill.hpp"
#include "facet/raster/seed_fill.hpp"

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

}  // namespace
}  // namespace facet::raster
