// Throughput of the core module's hot paths: fills, codecs, colour conversion, the thread
// pool's per-batch overhead, and the default demo end to end.
#include <benchmark/benchmark.h>

#include "demos/demo.hpp"
#include "facet/core/color_models.hpp"
#include "facet/core/png.hpp"
#include "facet/core/pnm.hpp"
#include "facet/core/thread_pool.hpp"
#include "facet/core/transfer.hpp"

namespace facet {
namespace {

ImageRgba8 test_image(int w, int h) {
  ImageRgba8 image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image(x, y) = {static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y),
                     static_cast<std::uint8_t>(x ^ y), 255};
  return image;
}

void BM_FillRgba8(benchmark::State& state) {
  ImageRgba8 image(1920, 1080);
  for (auto _ : state) {
    image.fill({1, 2, 3, 4});
    benchmark::DoNotOptimize(image.data());
  }
  state.SetBytesProcessed(state.iterations() * 1920 * 1080 * 4);
}
BENCHMARK(BM_FillRgba8);

void BM_EncodePng(benchmark::State& state) {
  const ImageRgba8 image = test_image(512, 512);
  for (auto _ : state) benchmark::DoNotOptimize(encode_png(image));
  state.SetItemsProcessed(state.iterations() * 512 * 512);
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

void BM_DecodePng(benchmark::State& state) {
  const auto bytes = encode_png(test_image(512, 512));
  for (auto _ : state) benchmark::DoNotOptimize(decode_png(bytes, "bench"));
  state.SetItemsProcessed(state.iterations() * 512 * 512);
}
BENCHMARK(BM_DecodePng)->Unit(benchmark::kMillisecond);

void BM_EncodeDecodePpm(benchmark::State& state) {
  const ImageRgba8 image = test_image(512, 512);
  for (auto _ : state) benchmark::DoNotOptimize(decode_pnm(encode_pnm(image), "bench"));
  state.SetItemsProcessed(state.iterations() * 512 * 512);
}
BENCHMARK(BM_EncodeDecodePpm)->Unit(benchmark::kMillisecond);

void BM_RgbToHsvAndBack(benchmark::State& state) {
  glm::dvec3 c{0.2, 0.4, 0.6};
  for (auto _ : state) {
    c = hsv_to_rgb(rgb_to_hsv(c));
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_RgbToHsvAndBack);

void BM_SrgbEncode8(benchmark::State& state) {
  float v = 0.0f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(srgb_encode_8(v));
    v = v < 1.0f ? v + 1e-4f : 0.0f;
  }
}
BENCHMARK(BM_SrgbEncode8);

// The cost of one batch of 64 empty tasks: what a frame pays to fan work out to the workers.
void BM_ThreadPoolBatch(benchmark::State& state) {
  ThreadPool pool(static_cast<int>(state.range(0)));
  for (auto _ : state) pool.run(64, [](std::size_t task, int) { benchmark::DoNotOptimize(task); });
}
BENCHMARK(BM_ThreadPoolBatch)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_DefaultDemo(benchmark::State& state) {
  ThreadPool pool(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(demos::default_demo().render(960, 360, pool));
}
BENCHMARK(BM_DefaultDemo)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace facet
