// Texture sampling per fragment: each filter on a 256×256 RGBA8 texture with its mipmaps, the
// coordinates walking a row of pixels at 1.5 texels per pixel (the `facet bench triangles
// --texture` workload), the level of detail from its derivatives.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture_environment.hpp"

namespace facet::pipeline {
namespace {

Texture bench_texture() {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> data(256 * 256 * 4);
  for (auto& b : data) b = static_cast<std::uint8_t>(byte(rng));
  Texture t(TextureTarget::k2d, TextureFormat::kRgba8);
  t.set_image(0, 256, 256, 1, std::span<const std::uint8_t>(data));
  t.generate_mipmaps();
  return t;
}

void sample(benchmark::State& state, TextureFilter min, TextureFilter mag) {
  const Texture t = bench_texture();
  TextureUnit unit;
  unit.texture = &t;
  unit.sampler.min_filter = min;
  unit.sampler.mag_filter = mag;
  unit.sampler.lod_log2 = LodLog2::kPiecewiseLinear;
  const float step = 1.5f / 256;
  glm::vec4 sum{0};
  float x = 0;
  for (auto _ : state) {
    for (int i = 0; i < 1024; ++i) {
      const glm::vec4 strq{x, 0.3f + 0.001f * static_cast<float>(i & 7), 0, 1};
      sum += apply_texture_unit(unit, {1, 1, 1, 1}, strq, {step, 0, 0, 0}, {0, step, 0, 0});
      x += step;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 1024);
}

void BM_SampleNearest(benchmark::State& s) {
  sample(s, TextureFilter::kNearest, TextureFilter::kNearest);
}
void BM_SampleBilinear(benchmark::State& s) {
  sample(s, TextureFilter::kLinear, TextureFilter::kLinear);
}
void BM_SampleTrilinear(benchmark::State& s) {
  sample(s, TextureFilter::kLinearMipmapLinear, TextureFilter::kLinear);
}
BENCHMARK(BM_SampleNearest);
BENCHMARK(BM_SampleBilinear);
BENCHMARK(BM_SampleTrilinear);

}  // namespace
}  // namespace facet::pipeline
