// Facet's side of the triangle benchmark.
#include "bench/triangle_bench.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/core/timing.hpp"
#include "facet/pipeline/color_shader.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/texture_environment.hpp"
#include "facet/pipeline/textured_color_shader.hpp"
#include "facet/shading/lit_shaders.hpp"

namespace facet::bench {

std::optional<BenchShading> parse_bench_shading(std::string_view name) {
  if (name == "flat") return BenchShading::kFlat;
  if (name == "gouraud") return BenchShading::kGouraud;
  if (name == "phong") return BenchShading::kPhong;
  return std::nullopt;
}

std::optional<pipeline::Sampler> bench_sampler(std::string_view name) {
  std::optional<pipeline::Sampler> s = pipeline::sampler_for_filtering(name);
  if (s) s->lod_log2 = pipeline::LodLog2::kPiecewiseLinear;
  return s;
}

// (Not in an anonymous namespace: members of TriangleFrames::State, a class of the header, have
// this type.)
struct TexturedTriangleVertex {
  glm::vec3 position;
  glm::vec3 color;
  glm::vec2 st;
};

// Everything a frame draws from, built once: the vertices, the framebuffer, the renderer, and
// the shader's program, texture and draw call.
struct TriangleFrames::State {
  State(const TriangleWorkload& w, int threads, const BenchShader& s)
      : shader(s), vertices(make_triangles(w)), fb(w.width, w.height), renderer(threads) {
    if (shader.shading == BenchShading::kPhong && (shader.lights < 1 || shader.lights > 8))
      throw_invalid_argument("lights", shader.lights, "must be in [1, 8]");
    if (shader.texture && shader.shading == BenchShading::kPhong)
      throw Error(ErrorKind::kInvalidArgument, "bench: textures go with flat or gouraud shading");
    renderer.state().depth_test = true;
    ortho = glm::ortho(0.0f, float(w.width), 0.0f, float(w.height), -1.0f, 1.0f);
    call.vertices = vertices;
    if (shader.shading == BenchShading::kFlat) layout.modes.fill(pipeline::Interpolation::kFlat);
    // Phong: the same triangles with normals, in eye coordinates equal to window ones.
    shading::LitUniforms lit;
    if (shader.shading == BenchShading::kPhong) {
      const std::vector<glm::vec3> normals = make_normals(w);
      for (std::size_t i = 0; i < vertices.size(); ++i)
        lit_vertices.push_back({vertices[i].position, normals[i]});
      lit.projection = ortho;
      lit.lights = bench_lights(w, shader.lights);
      lit.front = lit.back = bench_material();
      lit_call.vertices = lit_vertices;
    }
    program.emplace(lit);
    // Textured: the colours modulated by the benchmark's texture.
    if (shader.texture) {
      const std::vector<glm::vec2> st = make_texcoords(vertices);
      for (std::size_t i = 0; i < vertices.size(); ++i)
        textured.push_back({vertices[i].position, glm::vec3(vertices[i].color), st[i]});
      texture = bench_texture();
      unit.texture = &texture;
      unit.sampler = *shader.texture;
      textured_call.vertices = textured;
      textured_layout.derivatives = true;
      if (shader.shading == BenchShading::kFlat)
        std::fill_n(textured_layout.modes.begin(), 3, pipeline::Interpolation::kFlat);
    }
  }

  void frame() {
    renderer.clear(fb, {glm::vec4(0, 0, 0, 1), 1.0f, {}});
    if (shader.shading == BenchShading::kPhong) {
      renderer.draw(fb, lit_call, shading::PhongVertexShader{&*program},
                    shading::PhongFragmentShader{&*program});
      return;
    }
    const glm::mat4 m = ortho;
    if (shader.texture) {
      renderer.draw(
          fb, textured_call,
          [m](const TexturedTriangleVertex& v) {
            pipeline::ShadedVertex<5> out;
            out.position = m * glm::vec4(v.position, 1);
            out.varyings = {v.color.r, v.color.g, v.color.b, v.st.s, v.st.t};
            return out;
          },
          pipeline::TexturedColorShader(unit), textured_layout);
      return;
    }
    renderer.draw(
        fb, call,
        [m](const TriangleVertex& v) {
          pipeline::ShadedVertex<3> out;
          out.position = m * glm::vec4(v.position, 1);
          out.varyings = {v.color.r, v.color.g, v.color.b};
          return out;
        },
        pipeline::VaryingColorShader<3>{}, layout);
  }

  BenchShader shader;
  std::vector<TriangleVertex> vertices;
  pipeline::Framebuffer fb;
  pipeline::Renderer renderer;
  glm::mat4 ortho{1};
  pipeline::DrawCall<TriangleVertex> call;
  pipeline::VaryingLayout<3> layout;
  std::vector<shading::LitVertex> lit_vertices;
  pipeline::DrawCall<shading::LitVertex> lit_call;
  std::optional<shading::LitProgram> program;
  std::vector<TexturedTriangleVertex> textured;
  pipeline::Texture texture{pipeline::TextureTarget::k2d, pipeline::TextureFormat::kRgba8};
  pipeline::TextureUnit unit;
  pipeline::DrawCall<TexturedTriangleVertex> textured_call;
  pipeline::VaryingLayout<5> textured_layout;
};

TriangleFrames::TriangleFrames(const TriangleWorkload& w, int threads, const BenchShader& shader)
    : state_(std::make_unique<State>(w, threads, shader)) {}
TriangleFrames::~TriangleFrames() = default;

void TriangleFrames::frame() {
  state_->frame();
}

const ImageRgba8& TriangleFrames::color() const {
  return state_->fb.color();
}

TriangleTiming time_facet_triangles(const TriangleWorkload& w, int threads, int frames,
                                    const BenchShader& shader, ImageRgba8* last_frame) {
  TriangleFrames f(w, threads, shader);
  f.frame();  // warm-up: allocations and caches
  const double seconds = seconds_of([&] {
    for (int i = 0; i < frames; ++i) f.frame();
  });
  if (last_frame) *last_frame = f.color();
  TriangleTiming t;
  t.seconds_per_frame = seconds / frames;
  t.mtris_per_second = w.count / t.seconds_per_frame / 1e6;
  return t;
}

}  // namespace facet::bench
