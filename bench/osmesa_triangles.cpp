// The triangle workload of `facet bench triangles` through Mesa's OSMesa (llvmpipe) and through
// Facet, in one run, with the same thread count for both, their frames in turn; prints each
// one's median frame time, the ratio, and how closely the two last frames agree.
//
//   facet_osmesa_bench [--count N] [--size PX] [--width W] [--height H] [--threads T]
//                      [--frames F] [--shading flat|gouraud|phong] [--lights L]
//                      [--texture nearest|bilinear|trilinear] [--isa sse|avx2|avx512]
//
// --isa caps the instruction set of Facet's lanes (default: the widest the processor has); the
// line for Facet names the one its lanes ran with.
// Flat and Gouraud use GL 1.x vertex arrays with colours. Phong runs a GLSL program that
// evaluates the same lighting equation as Facet's Phong shader per fragment
// (reference::use_osmesa_phong), with the same normals, lights and material. Textured runs
// modulate the colours by the same texture and levels with the same filter (fixed function).
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "bench/triangle_bench.hpp"
#include "bench/triangle_workload.hpp"
#include "facet/core/error.hpp"
#include "facet/core/lanes.hpp"
#include "facet/core/timing.hpp"
#include "facet/shading/lighting.hpp"
#include "reference/osmesa_reference.hpp"

namespace {

using facet::bench::BenchShading;
using facet::bench::TriangleVertex;

[[noreturn]] void die(const std::string& why) {
  std::fprintf(stderr, "osmesa: %s\n", why.c_str());
  std::exit(1);
}

// The workload through OSMesa a frame at a time; the context stays current while it lives.
class OsmesaFrames {
 public:
  OsmesaFrames(const facet::bench::TriangleWorkload& w, const facet::bench::BenchShader& shader)
      : ctx_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr)),
        v_(facet::bench::make_triangles(w)) {
    if (!ctx_) die("cannot create a context");
    buffer_.assign(static_cast<std::size_t>(w.width) * w.height * 4, 0);
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w.width, w.height))
      die("cannot make the context current");
    renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    glViewport(0, 0, w.width, w.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    if (shader.shading == BenchShading::kPhong) {
      // Facet's Phong shader in GLSL, with the same lights and material as Facet's side.
      const std::vector<facet::shading::Light> lights =
          facet::bench::bench_lights(w, shader.lights);
      normals_ = facet::bench::make_normals(w);
      facet::reference::OsmesaPhongInputs in;
      in.positions = &v_[0].position;
      in.position_stride = sizeof(TriangleVertex);
      in.normals = normals_.data();
      in.projection = glm::ortho(0.0f, float(w.width), 0.0f, float(w.height), -1.0f, 1.0f);
      in.lighting = facet::shading::prepare_lighting({}, lights, facet::bench::bench_material());
      facet::reference::use_osmesa_phong(in);
    } else {
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glOrtho(0, w.width, 0, w.height, -1, 1);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glShadeModel(shader.shading == BenchShading::kFlat ? GL_FLAT : GL_SMOOTH);
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_COLOR_ARRAY);
      glVertexPointer(3, GL_FLOAT, sizeof(TriangleVertex), &v_[0].position);
      glColorPointer(4, GL_FLOAT, sizeof(TriangleVertex), &v_[0].color);
      if (shader.texture) {
        texcoords_ = facet::bench::make_texcoords(v_);
        texture_ = facet::bench::bench_texture();
        facet::reference::bind_osmesa_texture({&texture_, *shader.texture});
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, texcoords_.data());
      }
    }
    glClearColor(0, 0, 0, 1);
  }
  ~OsmesaFrames() { OSMesaDestroyContext(ctx_); }
  OsmesaFrames(const OsmesaFrames&) = delete;
  OsmesaFrames& operator=(const OsmesaFrames&) = delete;

  void frame() {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v_.size()));
    glFinish();
  }
  const std::vector<unsigned char>& buffer() const { return buffer_; }
  const std::string& renderer() const { return renderer_; }

 private:
  OSMesaContext ctx_;
  std::vector<unsigned char> buffer_;
  std::string renderer_;
  std::vector<TriangleVertex> v_;
  std::vector<glm::vec3> normals_;
  std::vector<glm::vec2> texcoords_;
  facet::pipeline::Texture texture_{facet::pipeline::TextureTarget::k2d,
                                    facet::pipeline::TextureFormat::kRgba8};
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int run(int argc, char** argv) {
  facet::bench::TriangleWorkload w;
  int threads = 2, frames = 10;
  std::string shading = "gouraud", texture, isa = "avx512";
  facet::bench::BenchShader shader;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--count")
      w.count = std::atoi(v.c_str());
    else if (k == "--size")
      w.leg = std::atof(v.c_str());
    else if (k == "--width")
      w.width = std::atoi(v.c_str());
    else if (k == "--height")
      w.height = std::atoi(v.c_str());
    else if (k == "--threads")
      threads = std::atoi(v.c_str());
    else if (k == "--frames")
      frames = std::atoi(v.c_str());
    else if (k == "--shading")
      shading = v;
    else if (k == "--lights")
      shader.lights = std::atoi(v.c_str());
    else if (k == "--texture")
      texture = v;
    else if (k == "--isa")
      isa = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const std::optional<BenchShading> s = facet::bench::parse_bench_shading(shading);
  if (w.count < 1 || frames < 1 || threads < 0 || w.width < 1 || w.height < 1 || w.leg <= 0 || !s ||
      shader.lights < 1 || shader.lights > 8) {
    std::fprintf(stderr, "bad arguments\n");
    return 2;
  }
  if (isa == "sse") {
    facet::simd::isa_limit() = facet::simd::Isa::kSse;
  } else if (isa == "avx2") {
    facet::simd::isa_limit() = facet::simd::Isa::kAvx2;
  } else if (isa != "avx512") {
    std::fprintf(stderr, "bad --isa (sse, avx2 or avx512)\n");
    return 2;
  }
  shader.shading = *s;
  if (!texture.empty()) {
    shader.texture = facet::bench::bench_sampler(texture);
    if (!shader.texture || *s == BenchShading::kPhong) {
      std::fprintf(stderr, "bad --texture (nearest, bilinear or trilinear; not with phong)\n");
      return 2;
    }
  }
  // glibc's malloc maps each block above its mmap threshold afresh, and page-faults it in, and
  // raises the threshold when such a block is freed: whether a renderer's per-frame blocks of
  // some megabytes come from the heap or from new mappings would depend on what the process
  // freed before. (llvmpipe's 10-pixel frame took 105 ms beside one version of Facet and 68 ms
  // beside the next, whose setup storage grows to twice the size; with these thresholds, 68 ms
  // beside both.) Fixed thresholds keep both renderers' blocks on the heap.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  // llvmpipe reads its thread count when the first context is created (0 = no worker threads).
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  // One warm-up frame each, then the two renderers' frames in turn, so that a change in the
  // machine's speed while the benchmark runs (other work on the host) falls on both alike.
  OsmesaFrames mesa(w, shader);
  facet::bench::TriangleFrames ours(w, threads, shader);
  mesa.frame();
  ours.frame();
  std::vector<double> mesa_times, facet_times;
  for (int i = 0; i < frames; ++i) {
    mesa_times.push_back(facet::seconds_of([&] { mesa.frame(); }));
    facet_times.push_back(facet::seconds_of([&] { ours.frame(); }));
  }
  const double mesa_time = median(mesa_times), facet_time = median(facet_times);
  const std::vector<unsigned char>& mesa_frame = mesa.buffer();
  const facet::ImageRgba8& facet_frame = ours.color();
  // Both frames have row 0 at the bottom.
  std::size_t close = 0;
  for (std::size_t i = 0; i < facet_frame.pixel_count(); ++i) {
    const facet::Rgba8 p = facet_frame.pixels()[i];
    const unsigned char* q = &mesa_frame[4 * i];
    close += std::max({std::abs(p.r - q[0]), std::abs(p.g - q[1]), std::abs(p.b - q[2])}) <= 2;
  }
  std::printf("workload: %d triangles, legs %g px, %dx%d, %d threads, %s", w.count, w.leg, w.width,
              w.height, threads, shading.c_str());
  if (shader.shading == BenchShading::kPhong) std::printf(" with %d lights", shader.lights);
  if (shader.texture) std::printf(", %s texture", texture.c_str());
  std::printf(", %d frames each, alternating (medians)\n", frames);
  std::printf("%-10s %10.3f ms/frame %10.3f Mtri/s  (%s)\n", "osmesa", mesa_time * 1e3,
              w.count / mesa_time / 1e6, mesa.renderer().c_str());
  const char* lanes = facet::simd::avx512() ? "8 lanes, AVX-512"
                      : facet::simd::avx2() ? "8 lanes, AVX2"
                                            : "4 lanes, SSE";
  std::printf("%-10s %10.3f ms/frame %10.3f Mtri/s  (%s)\n", "facet", facet_time * 1e3,
              w.count / facet_time / 1e6, lanes);
  std::printf("facet speed / osmesa speed: %.3f\n", mesa_time / facet_time);
  std::printf("last frames agree within 2/255 on %.2f%% of pixels\n",
              100.0 * double(close) / double(facet_frame.pixel_count()));
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const facet::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
