// Timing the triangle workload through Facet's pipeline.
#pragma once

#include <memory>
#include <optional>
#include <string_view>

#include "bench/triangle_workload.hpp"
#include "facet/core/image.hpp"

namespace facet::bench {

// Flat and Gouraud interpolate the vertex colours; Phong lights every fragment (lit_shaders.hpp).
enum class BenchShading { kFlat, kGouraud, kPhong };

// "flat", "gouraud" or "phong".
std::optional<BenchShading> parse_bench_shading(std::string_view name);

struct BenchShader {
  BenchShading shading = BenchShading::kGouraud;
  int lights = 4;  // Phong: 1 to 8 lights (bench_lights)
  // Gouraud and flat: the colour modulated by bench_texture() with this sampler (llvmpipe's
  // logarithm for λ, so that both renderers do the same work).
  std::optional<pipeline::Sampler> texture;
};

// "nearest", "bilinear" or "trilinear" (pipeline::sampler_for_filtering), with llvmpipe's λ
// logarithm and REPEAT; nullopt for anything else.
std::optional<pipeline::Sampler> bench_sampler(std::string_view name);

struct TriangleTiming {
  double seconds_per_frame = 0;
  double mtris_per_second = 0;
};

// The workload through Facet's pipeline a frame at a time (for a benchmark that alternates
// frames with a peer's, so that both see the same machine).
class TriangleFrames {
 public:
  TriangleFrames(const TriangleWorkload& w, int threads, const BenchShader& shader);
  ~TriangleFrames();
  TriangleFrames(const TriangleFrames&) = delete;
  TriangleFrames& operator=(const TriangleFrames&) = delete;

  // Clears colour and depth and draws every triangle with the depth test.
  void frame();
  // The last frame's colours.
  const ImageRgba8& color() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Renders `frames` frames (each: clear colour and depth, draw every triangle with the depth
// test) after one warm-up frame; the last frame is left in `last_frame` when given.
TriangleTiming time_facet_triangles(const TriangleWorkload& w, int threads, int frames,
                                    const BenchShader& shader, ImageRgba8* last_frame = nullptr);

}  // namespace facet::bench
