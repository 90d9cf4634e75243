// BSP trees (bsp_tree.hpp).
#include "facet/hsr/bsp_tree.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace facet::hsr {
namespace {

// Where a polygon lies against a plane: how many vertices each side.
struct Classification {
  int front = 0, back = 0;
};

Classification classify(const ScreenPolygon& p, glm::dvec3 n, double d) {
  Classification c;
  for (const glm::dvec3& v : p.vertices) {
    const int s = plane_side(n, d, v);
    c.front += s > 0;
    c.back += s < 0;
  }
  return c;
}

}  // namespace

int plane_side(glm::dvec3 n, double d, glm::dvec3 p) noexcept {
  const double s = glm::dot(n, p) + d;
  const double scale =
      std::abs(n.x * p.x) + std::abs(n.y * p.y) + std::abs(n.z * p.z) + std::abs(d);
  const double eps = 1e-10 * (scale + 1e-300);
  return s > eps ? 1 : (s < -eps ? -1 : 0);
}

std::pair<glm::dvec3, double> polygon_plane(const ScreenPolygon& p) noexcept {
  glm::dvec3 n(0), centre(0);
  for (std::size_t k = 0; k < p.vertices.size(); ++k) {
    const glm::dvec3 &a = p.vertices[k], &b = p.vertices[(k + 1) % p.vertices.size()];
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    centre += a;
  }
  centre /= static_cast<double>(p.vertices.size());
  const double len = glm::length(n);
  if (len > 0) n /= len;
  return {n, -glm::dot(n, centre)};
}

void split_polygon(const ScreenPolygon& p, glm::dvec3 n, double d, ScreenPolygon& front,
                   ScreenPolygon& back) {
  front = {{}, p.source};
  back = {{}, p.source};
  const std::size_t count = p.vertices.size();
  for (std::size_t k = 0; k < count; ++k) {
    const glm::dvec3 &a = p.vertices[k], &b = p.vertices[(k + 1) % count];
    const int sa = plane_side(n, d, a), sb = plane_side(n, d, b);
    if (sa >= 0) front.vertices.push_back(a);
    if (sa <= 0) back.vertices.push_back(a);
    if (sa * sb < 0) {
      // From the front end, so that the neighbour across this edge computes the same point.
      const glm::dvec3& f = sa > 0 ? a : b;
      const glm::dvec3& g = sa > 0 ? b : a;
      const double df = glm::dot(n, f) + d, dg = glm::dot(n, g) + d;
      const glm::dvec3 x = f + (df / (df - dg)) * (g - f);
      front.vertices.push_back(x);
      back.vertices.push_back(x);
    }
  }
  if (front.vertices.size() < 3) front.vertices.clear();
  if (back.vertices.size() < 3) back.vertices.clear();
}

BspTree::BspTree(std::span<const ScreenPolygon> polygons, BspHeuristic heuristic)
    : pieces_(polygons.begin(), polygons.end()) {
  struct Work {
    std::int32_t node;
    std::vector<std::uint32_t> polygons;
    int depth;
  };
  if (pieces_.empty()) return;
  std::vector<std::uint32_t> all(pieces_.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  nodes_.emplace_back();
  std::vector<Work> stack;
  stack.push_back({0, std::move(all), 1});
  while (!stack.empty()) {
    Work w = std::move(stack.back());
    stack.pop_back();
    depth_ = std::max(depth_, w.depth);
    // The splitter.
    std::size_t choice = 0;
    if (heuristic != BspHeuristic::kFirst && w.polygons.size() > 1) {
      const std::size_t candidates = std::min<std::size_t>(8, w.polygons.size());
      long best = -1;
      for (std::size_t c = 0; c < candidates; ++c) {
        const std::size_t at = c * w.polygons.size() / candidates;
        const auto [n, d] = polygon_plane(pieces_[w.polygons[at]]);
        long splits = 0, front = 0, back = 0;
        for (std::uint32_t q : w.polygons) {
          const Classification k = classify(pieces_[q], n, d);
          splits += k.front > 0 && k.back > 0;
          front += k.front > 0;
          back += k.back > 0;
        }
        const long cost =
            heuristic == BspHeuristic::kFewestSplits ? splits : 8 * splits + std::abs(front - back);
        if (best < 0 || cost < best) {
          best = cost;
          choice = at;
        }
      }
    }
    const auto [n, d] = polygon_plane(pieces_[w.polygons[choice]]);
    nodes_[static_cast<std::size_t>(w.node)].normal = n;
    nodes_[static_cast<std::size_t>(w.node)].offset = d;
    std::vector<std::uint32_t> front, back;
    for (std::size_t k = 0; k < w.polygons.size(); ++k) {
      const std::uint32_t q = w.polygons[k];
      if (k == choice) {
        nodes_[static_cast<std::size_t>(w.node)].polygons.push_back(q);
        continue;
      }
      const Classification c = classify(pieces_[q], n, d);
      if (c.front == 0 && c.back == 0) {
        nodes_[static_cast<std::size_t>(w.node)].polygons.push_back(q);
      } else if (c.back == 0) {
        front.push_back(q);
      } else if (c.front == 0) {
        back.push_back(q);
      } else {
        ScreenPolygon f, b;
        split_polygon(pieces_[q], n, d, f, b);
        ++splits_;
        if (!f.vertices.empty()) {
          front.push_back(static_cast<std::uint32_t>(pieces_.size()));
          pieces_.push_back(std::move(f));
        }
        if (!b.vertices.empty()) {
          back.push_back(static_cast<std::uint32_t>(pieces_.size()));
          pieces_.push_back(std::move(b));
        }
      }
    }
    if (!front.empty()) {
      const auto child = static_cast<std::int32_t>(nodes_.size());
      nodes_[static_cast<std::size_t>(w.node)].front = child;
      nodes_.emplace_back();
      stack.push_back({child, std::move(front), w.depth + 1});
    }
    if (!back.empty()) {
      const auto child = static_cast<std::int32_t>(nodes_.size());
      nodes_[static_cast<std::size_t>(w.node)].back = child;
      nodes_.emplace_back();
      stack.push_back({child, std::move(back), w.depth + 1});
    }
  }
}

std::vector<std::uint32_t> BspTree::back_to_front(const glm::dvec4& eye) const {
  std::vector<std::uint32_t> order;
  if (nodes_.empty()) return order;
  // An explicit stack of (node, whether its far side is done).
  struct Visit {
    std::int32_t node;
    bool far_done;
  };
  std::vector<Visit> stack{{0, false}};
  while (!stack.empty()) {
    Visit v = stack.back();
    stack.pop_back();
    const Node& n = nodes_[static_cast<std::size_t>(v.node)];
    const bool eye_in_front = glm::dot(n.normal, glm::dvec3(eye)) + n.offset * eye.w > 0;
    const std::int32_t far = eye_in_front ? n.back : n.front;
    const std::int32_t near = eye_in_front ? n.front : n.back;
    if (!v.far_done) {
      stack.push_back({v.node, true});
      if (far >= 0) stack.push_back({far, false});
      continue;
    }
    // Polygons in one plane: the later source first, so that of two overlapping ones the earlier
    // ends on top, as in the z-buffer.
    const std::size_t at = order.size();
    order.insert(order.end(), n.polygons.begin(), n.polygons.end());
    std::sort(
        order.begin() + static_cast<std::ptrdiff_t>(at), order.end(),
        [&](std::uint32_t a, std::uint32_t b) { return pieces_[a].source > pieces_[b].source; });
    if (near >= 0) stack.push_back({near, false});
  }
  return order;
}

std::vector<std::uint32_t> BspTree::front_to_back(const glm::dvec4& eye) const {
  std::vector<std::uint32_t> order = back_to_front(eye);
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace facet::hsr
