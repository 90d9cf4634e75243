// Ray casting with a bounding-volume hierarchy (ray_casting.hpp).
#include "facet/hsr/ray_casting.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include <glm/vec2.hpp>

#include "facet/hsr/frame.hpp"
#include "facet/hsr/polygon_fill.hpp"

namespace facet::hsr {
namespace {

constexpr std::uint32_t kLeafSize = 4;

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, z0 = x0;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  void add(const glm::dvec3& p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    z0 = std::min(z0, p.z);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
};

}  // namespace

PolygonBvh::PolygonBvh(const PolygonSet& set) : set_(set), order_(set.polygons.size()) {
  std::iota(order_.begin(), order_.end(), 0u);
  if (order_.empty()) return;
  std::vector<glm::dvec2> centre(set.polygons.size());
  std::vector<Box> box(set.polygons.size());
  for (std::size_t i = 0; i < set.polygons.size(); ++i) {
    for (const glm::dvec3& v : set.polygons[i].vertices) box[i].add(v);
    centre[i] = {0.5 * (box[i].x0 + box[i].x1), 0.5 * (box[i].y0 + box[i].y1)};
  }
  struct Work {
    std::int32_t node;
    std::uint32_t first, count;
  };
  nodes_.push_back({});
  std::vector<Work> stack{{0, 0, static_cast<std::uint32_t>(order_.size())}};
  while (!stack.empty()) {
    const Work w = stack.back();
    stack.pop_back();
    Box b, centres;
    for (std::uint32_t k = w.first; k < w.first + w.count; ++k) {
      const Box& q = box[order_[k]];
      b.add({q.x0, q.y0, q.z0});
      b.add({q.x1, q.y1, q.z0});
      centres.add({centre[order_[k]], 0});
    }
    Node& n = nodes_[static_cast<std::size_t>(w.node)];
    n = {b.x0, b.y0, b.x1, b.y1, b.z0, w.first, w.count, -1, -1};
    if (w.count <= kLeafSize) continue;
    // Split at the median along the wider axis of the centres.
    const int axis = centres.x1 - centres.x0 >= centres.y1 - centres.y0 ? 0 : 1;
    const auto begin = order_.begin() + w.first, end = begin + w.count, mid = begin + w.count / 2;
    std::nth_element(begin, mid, end, [&](std::uint32_t a, std::uint32_t c) {
      return centre[a][axis] < centre[c][axis] || (centre[a][axis] == centre[c][axis] && a < c);
    });
    const std::uint32_t half = w.count / 2;
    n.count = 0;
    n.left = static_cast<std::int32_t>(nodes_.size());
    n.right = n.left + 1;
    const std::int32_t left = n.left, right = n.right;
    nodes_.push_back({});
    nodes_.push_back({});
    stack.push_back({left, w.first, half});
    stack.push_back({right, w.first + half, w.count - half});
  }
}

std::optional<std::uint32_t> PolygonBvh::cast(double x, double y) const {
  std::optional<std::uint32_t> best;
  double best_depth = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[static_cast<std::size_t>(stack[--top])];
    if (x < n.x0 || x > n.x1 || y < n.y0 || y > n.y1 || n.z0 > best_depth) continue;
    if (n.count == 0) {
      stack[top++] = n.left;
      stack[top++] = n.right;
      continue;
    }
    for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
      const std::uint32_t i = order_[k];
      const ScreenPolygon& p = set_.polygons[i];
      if (!covers(p, x, y)) continue;
      const double z = set_.shades[p.source]->depth.at(x, y);
      if (z < best_depth || (z == best_depth && best && i < *best)) {
        best_depth = z;
        best = i;
      }
    }
  }
  return best;
}

ImageRgba8 render_ray_cast(const HsrScene& scene, const PolygonSet& set) {
  const PolygonBvh bvh(set);
  Frame frame(scene, set);
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      if (const std::optional<std::uint32_t> hit = bvh.cast(x + 0.5, y + 0.5))
        frame.shade(set.polygons[*hit], x, y);
    }
  }
  return frame.take();
}

}  // namespace facet::hsr
