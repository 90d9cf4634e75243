// Facet's side of the triangle benchmark.
#include "bench/triangle_bench.hpp"

#include <chrono>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/pipeline/renderer.hpp"

namespace facet::bench {

TriangleTiming time_facet_triangles(const TriangleWorkload& w, int threads, int frames,
                                    BenchShading shading) {
  const std::vector<TriangleVertex> vertices = make_triangles(w);
  pipeline::Framebuffer fb(w.width, w.height);
  pipeline::Renderer renderer(threads);
  renderer.state().depth_test = true;
  const glm::mat4 ortho = glm::ortho(0.0f, float(w.width), 0.0f, float(w.height), -1.0f, 1.0f);
  pipeline::DrawCall<TriangleVertex> call;
  call.vertices = vertices;
  pipeline::VaryingLayout<3> layout;
  if (shading == BenchShading::kFlat) layout.modes.fill(pipeline::Interpolation::kFlat);
  auto frame = [&] {
    fb.clear_color({0, 0, 0, 1});
    fb.clear_depth(1);
    renderer.draw(
        fb, call,
        [ortho](const TriangleVertex& v) {
          pipeline::ShadedVertex<3> out;
          out.position = ortho * glm::vec4(v.position, 1);
          out.varyings = {v.color.r, v.color.g, v.color.b};
          return out;
        },
        [](const pipeline::Fragment<3>& f, glm::vec4& color) {
          color = {f.varyings[0], f.varyings[1], f.varyings[2], 1};
          return true;
        },
        layout);
  };
  frame();  // warm-up: allocations and caches
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) frame();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  TriangleTiming t;
  t.seconds_per_frame = seconds / frames;
  t.mtris_per_second = w.count / t.seconds_per_frame / 1e6;
  return t;
}

}  // namespace facet::bench
