// The triangle workload of `facet bench triangles` through Mesa's OSMesa (llvmpipe) and through
// Facet, in one run, with the same thread count for both; prints both figures and the ratio.
//
//   facet_osmesa_bench [--count N] [--size PX] [--width W] [--height H] [--threads T]
//                      [--frames F] [--shading flat|gouraud]
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/triangle_bench.hpp"
#include "bench/triangle_workload.hpp"

namespace {

using facet::bench::TriangleVertex;

double time_osmesa(const facet::bench::TriangleWorkload& w, int frames, bool flat,
                   std::string& renderer) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) {
    std::fprintf(stderr, "osmesa: cannot create a context\n");
    std::exit(1);
  }
  std::vector<unsigned char> buffer(static_cast<std::size_t>(w.width) * w.height * 4);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w.width, w.height)) {
    std::fprintf(stderr, "osmesa: cannot make the context current\n");
    std::exit(1);
  }
  renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::vector<TriangleVertex> v = facet::bench::make_triangles(w);
  glViewport(0, 0, w.width, w.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w.width, 0, w.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(TriangleVertex), &v[0].position);
  glColorPointer(4, GL_FLOAT, sizeof(TriangleVertex), &v[0].color);
  glClearColor(0, 0, 0, 1);
  auto frame = [&] {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    glFinish();
  };
  frame();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) frame();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  OSMesaDestroyContext(ctx);
  return seconds / frames;
}

}  // namespace

int main(int argc, char** argv) {
  facet::bench::TriangleWorkload w;
  int threads = 2, frames = 10;
  bool flat = false;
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
      flat = v == "flat";
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  if (w.count < 1 || frames < 1 || threads < 0 || w.width < 1 || w.height < 1 || w.leg <= 0) {
    std::fprintf(stderr, "bad arguments\n");
    return 2;
  }
  // llvmpipe reads its thread count when the first context is created (0 = no worker threads).
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  std::string renderer;
  const double mesa = time_osmesa(w, frames, flat, renderer);
  const facet::bench::TriangleTiming facet = facet::bench::time_facet_triangles(
      w, threads, frames,
      flat ? facet::bench::BenchShading::kFlat : facet::bench::BenchShading::kGouraud);
  std::printf("workload: %d triangles, legs %g px, %dx%d, %d threads, %s, %d frames\n", w.count,
              w.leg, w.width, w.height, threads, flat ? "flat" : "gouraud", frames);
  std::printf("%-10s %10.3f ms/frame %10.3f Mtri/s  (%s)\n", "osmesa", mesa * 1e3,
              w.count / mesa / 1e6, renderer.c_str());
  std::printf("%-10s %10.3f ms/frame %10.3f Mtri/s\n", "facet", facet.seconds_per_frame * 1e3,
              facet.mtris_per_second);
  std::printf("facet speed / osmesa speed: %.3f\n", mesa / facet.seconds_per_frame);
  return 0;
}
