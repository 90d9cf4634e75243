// The pipeline's stages per triangle size (areas of 1, 10, 100 and 1000 pixels², right
// triangles at random positions in 512×512, so that the buffers stay in cache as a tile's do;
// one thread): setup (edge functions and plane
// equations), binning into 64×64 tiles, rasterization (coverage and a depth test that every
// fragment fails: traversal alone), and shading (coverage, interpolation, a Gouraud colour and
// the depth and colour writes). Items are triangles; "pixels" counts covered pixels.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "facet/pipeline/color_shader.hpp"
#include "facet/pipeline/tile_bins.hpp"
#include "facet/pipeline/triangle_raster.hpp"

namespace facet::pipeline {
namespace {

constexpr int kWidth = 512, kHeight = 512, kTriangles = 4096;

using Vertices = std::array<WindowVertex<3>, 3>;

std::vector<Vertices> triangles_of_area(double area) {
  const double leg = std::sqrt(2 * area);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0, kWidth - leg - 1), y(0, kHeight - leg - 1);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Vertices> out;
  for (int i = 0; i < kTriangles; ++i) {
    const double x0 = x(rng), y0 = y(rng);
    const float z = u(rng);
    Vertices v;
    v[0] = {x0, y0, z, 1, {u(rng), u(rng), u(rng)}};
    v[1] = {x0 + leg, y0, z, 1, {u(rng), u(rng), u(rng)}};
    v[2] = {x0, y0 + leg, z, 1, {u(rng), u(rng), u(rng)}};
    out.push_back(v);
  }
  return out;
}

std::vector<TriangleSetup<3>> setups_of_area(double area) {
  std::vector<TriangleSetup<3>> out;
  const PixelRect target{0, 0, kWidth, kHeight};
  for (const Vertices& v : triangles_of_area(area)) {
    TriangleSetup<3> t;
    if (setup_triangle(v[0], v[1], v[2], 0, {}, true, target, t)) out.push_back(t);
  }
  return out;
}

double area_of(const benchmark::State& state) {
  return static_cast<double>(state.range(0));
}

void BM_Setup(benchmark::State& state) {
  const std::vector<Vertices> tris = triangles_of_area(area_of(state));
  const PixelRect target{0, 0, kWidth, kHeight};
  TriangleSetup<3> t;
  for (auto _ : state) {
    for (const Vertices& v : tris) {
      benchmark::DoNotOptimize(setup_triangle(v[0], v[1], v[2], 0, {}, true, target, t));
      benchmark::ClobberMemory();
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(tris.size()));
}

void BM_Binning(benchmark::State& state) {
  const std::vector<TriangleSetup<3>> setups = setups_of_area(area_of(state));
  TileBins bins;
  bins.reset(kWidth, kHeight);
  for (auto _ : state) {
    for (std::size_t i = 0; i < setups.size(); ++i)
      bins.add(static_cast<std::uint32_t>(i), setups[i].bounds);
    benchmark::DoNotOptimize(bins.occupied().data());
    bins.clear();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(setups.size()));
}

// Draws every triangle over the whole target; counts the covered pixels once.
void draw(benchmark::State& state, bool shade) {
  const std::vector<TriangleSetup<3>> setups = setups_of_area(area_of(state));
  Framebuffer fb(kWidth, kHeight);
  RenderState rs;
  rs.depth_test = true;
  rs.depth_func = shade ? CompareFunc::kAlways : CompareFunc::kLess;
  fb.clear_depth(0);  // with kLess, every fragment fails the test
  VaryingColorShader<3> shader;
  const PixelRect target{0, 0, kWidth, kHeight};
  for (auto _ : state) {
    for (const TriangleSetup<3>& t : setups) rasterize_triangle(t, target, rs, fb, shader);
    benchmark::ClobberMemory();
  }
  // Pixels: what the shaded pass writes, counted on a cleared buffer.
  Framebuffer count_fb(kWidth, kHeight);
  count_fb.clear_color({0, 0, 0, 0});
  RenderState count_rs;
  count_rs.blend = {true, BlendFactor::kOne, BlendFactor::kOne, BlendFactor::kOne,
                    BlendFactor::kOne};
  struct One {
    bool operator()(const Fragment<3>&, glm::vec4& c) const {
      c = {0, 0, 0, 1.0f / 255};
      return true;
    }
  };
  One one;
  std::int64_t pixels = 0;
  for (const TriangleSetup<3>& t : setups) rasterize_triangle(t, target, count_rs, count_fb, one);
  for (const Rgba8& p : count_fb.color().pixels()) pixels += p.a;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(setups.size()));
  state.counters["pixels"] = benchmark::Counter(static_cast<double>(pixels),
                                                benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Raster(benchmark::State& state) {
  draw(state, false);
}
void BM_Shade(benchmark::State& state) {
  draw(state, true);
}

BENCHMARK(BM_Setup)->Arg(1)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_Binning)->Arg(1)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_Raster)->Arg(1)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_Shade)->Arg(1)->Arg(10)->Arg(100)->Arg(1000);

}  // namespace
}  // namespace facet::pipeline
