// Facet's side of the triangle benchmark.
#include "bench/triangle_bench.hpp"

#include <chrono>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/shading/lit_shaders.hpp"

namespace facet::bench {

std::optional<BenchShading> parse_bench_shading(std::string_view name) {
  if (name == "flat") return BenchShading::kFlat;
  if (name == "gouraud") return BenchShading::kGouraud;
  if (name == "phong") return BenchShading::kPhong;
  return std::nullopt;
}

TriangleTiming time_facet_triangles(const TriangleWorkload& w, int threads, int frames,
                                    const BenchShader& shader, ImageRgba8* last_frame) {
  if (shader.shading == BenchShading::kPhong && (shader.lights < 1 || shader.lights > 8))
    throw_invalid_argument("lights", shader.lights, "must be in [1, 8]");
  const std::vector<TriangleVertex> vertices = make_triangles(w);
  pipeline::Framebuffer fb(w.width, w.height);
  pipeline::Renderer renderer(threads);
  renderer.state().depth_test = true;
  const glm::mat4 ortho = glm::ortho(0.0f, float(w.width), 0.0f, float(w.height), -1.0f, 1.0f);
  pipeline::DrawCall<TriangleVertex> call;
  call.vertices = vertices;
  pipeline::VaryingLayout<3> layout;
  if (shader.shading == BenchShading::kFlat) layout.modes.fill(pipeline::Interpolation::kFlat);
  // Phong: the same triangles with normals, in eye coordinates equal to window ones.
  std::vector<shading::LitVertex> lit_vertices;
  shading::LitUniforms lit;
  pipeline::DrawCall<shading::LitVertex> lit_call;
  if (shader.shading == BenchShading::kPhong) {
    const std::vector<glm::vec3> normals = make_normals(w);
    for (std::size_t i = 0; i < vertices.size(); ++i)
      lit_vertices.push_back({vertices[i].position, normals[i]});
    lit.projection = ortho;
    lit.lights = bench_lights(w, shader.lights);
    lit.front = lit.back = bench_material();
    lit_call.vertices = lit_vertices;
  }
  const shading::LitProgram program(lit);
  auto frame = [&] {
    fb.clear_color({0, 0, 0, 1});
    fb.clear_depth(1);
    if (shader.shading == BenchShading::kPhong) {
      renderer.draw(fb, lit_call, shading::PhongVertexShader{&program},
                    shading::PhongFragmentShader{&program});
      return;
    }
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
  if (last_frame) *last_frame = fb.color();
  TriangleTiming t;
  t.seconds_per_frame = seconds / frames;
  t.mtris_per_second = w.count / t.seconds_per_frame / 1e6;
  return t;
}

}  // namespace facet::bench
