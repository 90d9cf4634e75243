// Clipping throughput: the five line clippers on one random set of segments, Sutherland–Hodgman
// against Clipper on the same polygons, and the 4D triangle clipper of the pipeline.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/glm.hpp>
#include <polyclipping/clipper.hpp>

#include "facet/clip/cohen_sutherland.hpp"
#include "facet/clip/cyrus_beck.hpp"
#include "facet/clip/homogeneous_clip.hpp"
#include "facet/clip/liang_barsky.hpp"
#include "facet/clip/midpoint_subdivision.hpp"
#include "facet/clip/nicholl_lee_nicholl.hpp"
#include "facet/clip/sutherland_hodgman.hpp"

namespace facet::clip {
namespace {

const ClipWindow kWindow = ClipWindow::make(0, 0, 10, 10);

const std::vector<Segment>& segments() {
  static const std::vector<Segment> s = [] {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-10, 20);
    std::vector<Segment> v;
    for (int i = 0; i < 4096; ++i) v.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}});
    return v;
  }();
  return s;
}

template <typename Clip>
void run_lines(benchmark::State& state, Clip clip) {
  const auto& s = segments();
  for (auto _ : state) {
    int visible = 0;
    for (const Segment& seg : s) visible += clip(seg.p0, seg.p1).has_value();
    benchmark::DoNotOptimize(visible);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.size()));
}

void BM_CohenSutherland(benchmark::State& st) {
  run_lines(st, [](auto a, auto b) { return cohen_sutherland(a, b, kWindow); });
}
void BM_LiangBarsky(benchmark::State& st) {
  run_lines(st, [](auto a, auto b) { return liang_barsky(a, b, kWindow); });
}
void BM_CyrusBeck(benchmark::State& st) {
  static const ConvexWindow w = ConvexWindow::from(kWindow);
  run_lines(st, [](auto a, auto b) { return cyrus_beck(a, b, w); });
}
void BM_NichollLeeNicholl(benchmark::State& st) {
  run_lines(st, [](auto a, auto b) { return nicholl_lee_nicholl(a, b, kWindow); });
}
void BM_MidpointSubdivision(benchmark::State& st) {
  run_lines(st, [](auto a, auto b) { return midpoint_subdivision(a, b, kWindow); });
}
BENCHMARK(BM_CohenSutherland);
BENCHMARK(BM_LiangBarsky);
BENCHMARK(BM_CyrusBeck);
BENCHMARK(BM_NichollLeeNicholl);
BENCHMARK(BM_MidpointSubdivision);

// 256 random 12-vertex star polygons against a convex octagon.
struct PolygonSet {
  std::vector<Polygon> subjects;
  Polygon window;
};
const PolygonSet& polygons() {
  static const PolygonSet set = [] {
    PolygonSet p;
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> c(-3, 3), r(1, 6);
    for (int n = 0; n < 256; ++n) {
      Polygon s;
      const glm::dvec2 centre{c(rng), c(rng)};
      for (int i = 0; i < 12; ++i) {
        const double a = 2 * std::numbers::pi * i / 12;
        s.push_back(centre + r(rng) * glm::dvec2(std::cos(a), std::sin(a)));
      }
      p.subjects.push_back(s);
    }
    for (int i = 0; i < 8; ++i) {
      const double a = 2 * std::numbers::pi * i / 8;
      p.window.push_back(4.0 * glm::dvec2(std::cos(a), std::sin(a)));
    }
    return p;
  }();
  return set;
}

void BM_SutherlandHodgman(benchmark::State& state) {
  const PolygonSet& p = polygons();
  const ConvexWindow w(p.window);
  for (auto _ : state) {
    for (const Polygon& s : p.subjects) benchmark::DoNotOptimize(sutherland_hodgman(s, w));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.subjects.size()));
}
BENCHMARK(BM_SutherlandHodgman);

void BM_ClipperIntersection(benchmark::State& state) {
  const PolygonSet& p = polygons();
  auto path = [](const Polygon& poly) {
    ClipperLib::Path out;
    for (glm::dvec2 v : poly)
      out.push_back({std::llround(v.x * 1048576), std::llround(v.y * 1048576)});
    return out;
  };
  std::vector<ClipperLib::Path> subjects;
  for (const Polygon& s : p.subjects) subjects.push_back(path(s));
  const ClipperLib::Path window = path(p.window);
  for (auto _ : state) {
    for (const auto& s : subjects) {
      ClipperLib::Clipper c;
      c.AddPath(s, ClipperLib::ptSubject, true);
      c.AddPath(window, ClipperLib::ptClip, true);
      ClipperLib::Paths out;
      c.Execute(ClipperLib::ctIntersection, out);
      benchmark::DoNotOptimize(out);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(subjects.size()));
}
BENCHMARK(BM_ClipperIntersection);

// Triangles in clip space, about a third crossing some plane, with 8 float varyings.
struct Vertex {
  glm::vec4 position;
  float varyings[8];
};

void BM_ClipTriangles4d(benchmark::State& state) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.4f, 1.4f), w(0.6f, 1.2f);
  std::vector<Vertex> v(3 * 4096);
  for (Vertex& x : v) {
    const float ww = w(rng);
    x.position = {u(rng) * ww, u(rng) * ww, u(rng) * ww, ww};
    for (float& a : x.varyings) a = u(rng);
  }
  const auto position = [](const Vertex& x) -> const glm::vec4& { return x.position; };
  const auto lerp = [](const Vertex& a, const Vertex& b, double t) {
    Vertex r;
    const float f = static_cast<float>(t);
    r.position = a.position + f * (b.position - a.position);
    for (int i = 0; i < 8; ++i) r.varyings[i] = a.varyings[i] + f * (b.varyings[i] - a.varyings[i]);
    return r;
  };
  for (auto _ : state) {
    int kept = 0;
    for (std::size_t i = 0; i < v.size(); i += 3) {
      const std::uint8_t codes = clip_outcode(v[i].position) | clip_outcode(v[i + 1].position) |
                                 clip_outcode(v[i + 2].position);
      if (codes == 0) {  // the pipeline's fast path: nothing to clip
        ++kept;
        continue;
      }
      ClipPolygon<Vertex, 10> poly, scratch;
      poly.push(v[i]);
      poly.push(v[i + 1]);
      poly.push(v[i + 2]);
      kept += clip_polygon(poly, scratch, kClipAllPlanes, position, lerp) > 0;
    }
    benchmark::DoNotOptimize(kept);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(v.size() / 3));
}
BENCHMARK(BM_ClipTriangles4d);

}  // namespace
}  // namespace facet::clip
