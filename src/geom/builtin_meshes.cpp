// The colour cube.
#include "facet/geom/builtin_meshes.hpp"

namespace facet::geom {

Mesh color_cube() {
  static constexpr float kCorners[8][3] = {
      {-0.5f, -0.5f, 0.5f},  {-0.5f, 0.5f, 0.5f},  {0.5f, 0.5f, 0.5f},  {0.5f, -0.5f, 0.5f},
      {-0.5f, -0.5f, -0.5f}, {-0.5f, 0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}};
  static constexpr std::uint32_t kQuads[6][4] = {{1, 0, 3, 2}, {2, 3, 7, 6}, {3, 0, 4, 7},
                                                 {6, 5, 1, 2}, {4, 5, 6, 7}, {5, 4, 0, 1}};
  Mesh m;
  for (const auto& c : kCorners) {
    m.positions.push_back({c[0], c[1], c[2]});
    m.colors.push_back({c[0] + 0.5f, c[1] + 0.5f, c[2] + 0.5f, 1.0f});
  }
  for (const auto& q : kQuads) {
    for (std::uint32_t i : {q[0], q[1], q[2], q[0], q[2], q[3]}) m.indices.push_back(i);
  }
  return m;
}

}  // namespace facet::geom
