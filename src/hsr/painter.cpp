// The painter's algorithm (painter.hpp).
#include "facet/hsr/painter.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "facet/hsr/frame.hpp"

namespace facet::hsr {

std::vector<std::uint32_t> painter_order(const PolygonSet& set) {
  std::vector<double> far(set.polygons.size());
  for (std::size_t i = 0; i < set.polygons.size(); ++i) {
    double z = -std::numeric_limits<double>::infinity();
    for (const glm::dvec3& v : set.polygons[i].vertices) z = std::max(z, v.z);
    far[i] = z;
  }
  std::vector<std::uint32_t> order(set.polygons.size());
  std::iota(order.begin(), order.end(), 0u);
  // Of equal depths the higher index first, so the lower ends on top, as in the z-buffer.
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return far[a] > far[b] || (far[a] == far[b] && a > b);
  });
  return order;
}

ImageRgba8 render_painter(const HsrScene& scene, const PolygonSet& set) {
  std::vector<ScreenPolygon> sorted;
  for (std::uint32_t i : painter_order(set)) sorted.push_back(set.polygons[i]);
  Frame frame(scene, set);
  frame.paint(sorted);
  return frame.take();
}

}  // namespace facet::hsr
