// The workload of `facet bench triangles` and of the OSMesa peer program, so both draw exactly
// the same: N right-isosceles triangles with legs of `leg` pixels along +x and +y, at uniformly
// random window positions and depths, with random per-vertex colours, from a fixed seed.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::bench {

struct TriangleVertex {
  glm::vec3 position;  // window x, y in pixels; z in [−1, 1] (an orthographic depth)
  glm::vec4 color;
};

struct TriangleWorkload {
  int count = 100000;
  double leg = 10;
  int width = 1920, height = 1080;
  std::uint32_t seed = 1;
};

// 3·count vertices, a triangle per three, counter-clockwise.
std::vector<TriangleVertex> make_triangles(const TriangleWorkload& w);

}  // namespace facet::bench
