// Timing the triangle workload through Facet's pipeline.
#pragma once

#include "bench/triangle_workload.hpp"

namespace facet::bench {

enum class BenchShading { kFlat, kGouraud };

struct TriangleTiming {
  double seconds_per_frame = 0;
  double mtris_per_second = 0;
};

// Renders `frames` frames (each: clear colour and depth, draw every triangle with the depth
// test) after one warm-up frame.
TriangleTiming time_facet_triangles(const TriangleWorkload& w, int threads, int frames,
                                    BenchShading shading);

}  // namespace facet::bench
