// Polygon tessellation under a winding rule: the arrangement, the faces' winding numbers, the
// region's boundary and ear clipping, as the header lays out.
#include "facet/geom/polygon_tessellation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "facet/core/error.hpp"

namespace facet::geom {

bool winding_inside(WindingRule rule, int winding) noexcept {
  switch (rule) {
    case WindingRule::kOdd:
      return (winding & 1) != 0;
    case WindingRule::kNonZero:
      return winding != 0;
    case WindingRule::kPositive:
      return winding > 0;
    case WindingRule::kNegative:
      return winding < 0;
    case WindingRule::kAbsGeqTwo:
      return winding >= 2 || winding <= -2;
  }
  return false;
}

namespace {

using glm::dvec2;

double cross(dvec2 a, dvec2 b) {
  return a.x * b.y - a.y * b.x;
}
// Twice the signed area of triangle abc: positive when it turns counter-clockwise.
double orient(dvec2 a, dvec2 b, dvec2 c) {
  return cross(b - a, c - a);
}
// Whether p, on the line through a and b, lies strictly between them.
bool strictly_between(dvec2 a, dvec2 b, dvec2 p) {
  return glm::dot(p - a, b - a) > 0 && glm::dot(p - b, a - b) > 0;
}

// ---- 1. The arrangement ---------------------------------------------------------------------

// The graph's vertices: the input's, with those at one position made one, and the crossings.
// Crossings that land within a hair of a vertex (three edges through one point, an edge through
// another's end) are that vertex.
class VertexSet {
 public:
  VertexSet(std::span<const dvec2> points, PolygonTessellation& out) : out_(out) {
    double extent = 0;
    for (const dvec2& p : points) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
    cell_ = std::max(extent, 1e-300) * 1e-12;
    positions_.reserve(points.size());
    representative_.reserve(points.size());
    for (const dvec2& p : points) {
      const dvec2 q = p + 0.0;  // −0 is +0
      const auto [it, fresh] =
          exact_.try_emplace(std::pair{q.x, q.y}, static_cast<int>(representative_.size()));
      representative_.push_back(it->second);
      positions_.push_back(q);
      if (fresh) insert_near(it->second);
    }
  }

  int representative(int input) const { return representative_[static_cast<std::size_t>(input)]; }
  dvec2 position(int v) const { return positions_[static_cast<std::size_t>(v)]; }
  std::size_t size() const { return positions_.size(); }

  // The vertex where input edges (a, b) and (c, d) cross, at a + t(b − a) = c + u(d − c).
  int crossing(int a, int b, double t, int c, int d, double u) {
    const dvec2 p = position(a) + t * (position(b) - position(a));
    if (const int near = find_near(p); near >= 0) return near;
    const int v = static_cast<int>(positions_.size());
    positions_.push_back(p);
    out_.crossings.push_back({p, {a, b, c, d}, {0.5 * (1 - t), 0.5 * t, 0.5 * (1 - u), 0.5 * u}});
    insert_near(v);
    return v;
  }

 private:
  struct PositionHash {
    std::size_t operator()(const std::pair<double, double>& p) const noexcept {
      const std::uint64_t x = std::bit_cast<std::uint64_t>(p.first);
      const std::uint64_t y = std::bit_cast<std::uint64_t>(p.second);
      return static_cast<std::size_t>(x * 0x9E3779B97F4A7C15ull ^ (y + (x << 6) + (x >> 2)));
    }
  };
  std::pair<std::int64_t, std::int64_t> cell_of(dvec2 p) const {
    return {static_cast<std::int64_t>(std::floor(p.x / cell_)),
            static_cast<std::int64_t>(std::floor(p.y / cell_))};
  }
  static std::uint64_t cell_key(std::int64_t i, std::int64_t j) {
    return static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(j);
  }
  void insert_near(int v) {
    const auto [i, j] = cell_of(position(v));
    near_.emplace(cell_key(i, j), v);
  }
  int find_near(dvec2 p) const {
    const auto [i, j] = cell_of(p);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        const auto [first, last] = near_.equal_range(cell_key(i + di, j + dj));
        for (auto it = first; it != last; ++it) {
          const dvec2 q = position(it->second);
          if (std::abs(q.x - p.x) <= cell_ && std::abs(q.y - p.y) <= cell_) return it->second;
        }
      }
    return -1;
  }

  PolygonTessellation& out_;
  double cell_ = 0;
  std::vector<dvec2> positions_;
  std::vector<int> representative_;
  std::unordered_map<std::pair<double, double>, int, PositionHash> exact_;
  std::unordered_multimap<std::uint64_t, int> near_;  // by grid cell
};

// An input edge between graph vertices, and the vertices found on it, by parameter along it.
struct InputEdge {
  int from, to;                // graph vertices
  int source_from, source_to;  // input vertices (a crossing's sources)
  double min_x, max_x;
  std::vector<std::pair<double, int>> splits;
};

void find_crossings(const InputEdge& e, const InputEdge& f, VertexSet& vertices,
                    std::vector<InputEdge>& edges, std::size_t ei, std::size_t fi) {
  const dvec2 a = vertices.position(e.from), b = vertices.position(e.to);
  const dvec2 c = vertices.position(f.from), d = vertices.position(f.to);
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  const auto split = [&](std::size_t edge, int v) {
    InputEdge& g = edges[edge];
    const dvec2 p = vertices.position(g.from), q = vertices.position(g.to);
    const double t = glm::dot(vertices.position(v) - p, q - p) / glm::dot(q - p, q - p);
    g.splits.emplace_back(t, v);
  };
  // An end of one edge on the other edge (touching, or overlapping along a line).
  const auto touch = [&](double o, int v, std::size_t edge, dvec2 p, dvec2 q) {
    if (o == 0 && v != edges[edge].from && v != edges[edge].to &&
        strictly_between(p, q, vertices.position(v)))
      split(edge, v);
  };
  touch(o1, f.from, ei, a, b);
  touch(o2, f.to, ei, a, b);
  touch(o3, e.from, fi, c, d);
  touch(o4, e.to, fi, c, d);
  const bool crosses =
      ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
  if (!crosses) return;
  const double t = o3 / (o3 - o4), u = o1 / (o1 - o2);
  const int v = vertices.crossing(e.source_from, e.source_to, t, f.source_from, f.source_to, u);
  if (v != e.from && v != e.to) edges[ei].splits.emplace_back(t, v);
  if (v != f.from && v != f.to) edges[fi].splits.emplace_back(u, v);
}

// An edge of the planar graph, from the lower-numbered vertex: winding change `delta` crossing it
// from its right to its left.
struct GraphEdge {
  int from, to, delta;
};

std::vector<GraphEdge> arrangement(std::span<const int> contour_sizes, VertexSet& vertices) {
  std::vector<InputEdge> edges;
  int first = 0;
  for (const int size : contour_sizes) {
    for (int k = 0; k < size; ++k) {
      const int i = first + k, j = first + (k + 1) % size;
      const int from = vertices.representative(i), to = vertices.representative(j);
      if (from == to) continue;
      const dvec2 p = vertices.position(from), q = vertices.position(to);
      edges.push_back({from, to, i, j, std::min(p.x, q.x), std::max(p.x, q.x), {}});
    }
    first += size;
  }

  // Pairs whose x ranges overlap, by a sweep along x.
  std::vector<std::size_t> order(edges.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return edges[i].min_x < edges[j].min_x; });
  std::vector<std::size_t> active;
  for (const std::size_t i : order) {
    std::erase_if(active, [&](std::size_t j) { return edges[j].max_x < edges[i].min_x; });
    for (const std::size_t j : active) {
      const InputEdge& e = edges[i];
      const InputEdge& f = edges[j];
      const bool same = (e.from == f.from && e.to == f.to) || (e.from == f.to && e.to == f.from);
      if (!same) find_crossings(edges[i], edges[j], vertices, edges, i, j);
    }
    active.push_back(i);
  }

  // The pieces, with their winding changes summed over coincident pieces.
  std::unordered_map<std::uint64_t, int> delta;
  std::vector<std::uint64_t> keys;
  for (InputEdge& e : edges) {
    std::sort(e.splits.begin(), e.splits.end());
    int at = e.from;
    const auto piece = [&](int to) {
      if (to == at) return;
      const int lo = std::min(at, to), hi = std::max(at, to);
      const std::uint64_t k = static_cast<std::uint64_t>(lo) << 32 | static_cast<std::uint32_t>(hi);
      const auto [it, fresh] = delta.try_emplace(k, 0);
      if (fresh) keys.push_back(k);
      it->second += at == lo ? 1 : -1;
      at = to;
    };
    for (const auto& [t, v] : e.splits) piece(v);
    piece(e.to);
  }
  std::vector<GraphEdge> graph;
  for (const std::uint64_t k : keys)
    if (const int d = delta[k]; d != 0)
      graph.push_back({static_cast<int>(k >> 32), static_cast<int>(k & 0xFFFFFFFFu), d});
  return graph;
}

// ---- 2. The faces ---------------------------------------------------------------------------

// Half-edge 2e runs along graph edge e, 2e + 1 against it.
class PlanarGraph {
 public:
  PlanarGraph(std::vector<GraphEdge> edges, const VertexSet& vertices)
      : edges_(std::move(edges)), vertices_(vertices), next_(2 * edges_.size()) {
    std::vector<std::vector<int>> outgoing(vertices.size());
    for (int h = 0; h < half_edges(); ++h)
      outgoing[static_cast<std::size_t>(origin(h))].push_back(h);
    std::vector<int> rank(next_.size());
    for (std::vector<int>& around : outgoing) {
      std::sort(around.begin(), around.end(), [&](int g, int h) { return by_angle(g, h); });
      for (std::size_t k = 0; k < around.size(); ++k)
        rank[static_cast<std::size_t>(around[k])] = static_cast<int>(k);
    }
    // Along the face on h's left, after h comes the edge out of h's end that is next clockwise
    // from h's twin.
    for (int h = 0; h < half_edges(); ++h) {
      const std::vector<int>& around = outgoing[static_cast<std::size_t>(origin(twin(h)))];
      const std::size_t m = around.size();
      const std::size_t k = static_cast<std::size_t>(rank[static_cast<std::size_t>(twin(h))]);
      next_[static_cast<std::size_t>(h)] = around[(k + m - 1) % m];
    }
  }

  int half_edges() const { return static_cast<int>(next_.size()); }
  static int twin(int h) { return h ^ 1; }
  int next(int h) const { return next_[static_cast<std::size_t>(h)]; }
  int origin(int h) const {
    const GraphEdge& e = edges_[static_cast<std::size_t>(h >> 1)];
    return (h & 1) == 0 ? e.from : e.to;
  }
  int destination(int h) const { return origin(twin(h)); }
  // The winding number's change from the right of h to its left.
  int delta(int h) const {
    const int d = edges_[static_cast<std::size_t>(h >> 1)].delta;
    return (h & 1) == 0 ? d : -d;
  }
  dvec2 direction(int h) const {
    return vertices_.position(destination(h)) - vertices_.position(origin(h));
  }

  // The winding number of the face on each half-edge's left.
  std::vector<int> left_windings() const {
    constexpr int kUnknown = std::numeric_limits<int>::min();
    std::vector<int> left(next_.size(), kUnknown);
    std::vector<int> part, queue;
    for (int start = 0; start < half_edges(); ++start) {
      if (left[static_cast<std::size_t>(start)] != kUnknown) continue;
      // The connected part of the graph holding `start`, through next and twin.
      part.assign(1, start);
      left[static_cast<std::size_t>(start)] = 0;
      for (std::size_t k = 0; k < part.size(); ++k)
        for (const int g : {next(part[k]), twin(part[k])})
          if (left[static_cast<std::size_t>(g)] == kUnknown) {
            left[static_cast<std::size_t>(g)] = 0;
            part.push_back(g);
          }
      // One face's winding number by a ray, then the rest across the edges.
      // (Every part has a non-horizontal edge: its edges' changes balance at each vertex.)
      const auto upright =
          std::find_if(part.begin(), part.end(), [&](int h) { return direction(h).y != 0; });
      const int seed = upright != part.end() ? *upright : start;
      for (const int h : part) left[static_cast<std::size_t>(h)] = kUnknown;
      left[static_cast<std::size_t>(seed)] = seed_winding(seed);
      queue.assign(1, seed);
      while (!queue.empty()) {
        const int h = queue.back();
        queue.pop_back();
        const int w = left[static_cast<std::size_t>(h)];
        for (const auto& [g, wg] : {std::pair{next(h), w}, std::pair{twin(h), w - delta(h)}})
          if (left[static_cast<std::size_t>(g)] == kUnknown) {
            left[static_cast<std::size_t>(g)] = wg;
            queue.push_back(g);
          }
      }
    }
    return left;
  }

 private:
  // Counter-clockwise from +x: the upper half-plane (and +x) first, then by the cross product.
  bool by_angle(int g, int h) const {
    const dvec2 a = direction(g), b = direction(h);
    const bool lower_a = a.y < 0 || (a.y == 0 && a.x < 0);
    const bool lower_b = b.y < 0 || (b.y == 0 && b.x < 0);
    if (lower_a != lower_b) return lower_b;
    return cross(a, b) > 0;
  }

  // The winding number on the left of the non-horizontal half-edge h: a ray from its midpoint
  // to +x counts every other edge it crosses, +delta going up and −delta going down (an edge
  // counts at its lower end and not its upper one, so a vertex on the ray counts once); h itself
  // adds its change on its left when it points up, the side the ray starts on.
  int seed_winding(int h) const {
    const dvec2 m = 0.5 * (vertices_.position(origin(h)) + vertices_.position(destination(h)));
    int winding = 0;
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      if (static_cast<int>(e) == h >> 1) continue;
      dvec2 lower = vertices_.position(edges_[e].from), upper = vertices_.position(edges_[e].to);
      int up = edges_[e].delta;  // the change crossing it going right to left, drawn lower→upper
      if (lower.y > upper.y) {
        std::swap(lower, upper);
        up = -up;
      }
      if (lower.y <= m.y && m.y < upper.y && orient(lower, upper, m) > 0) winding += up;
    }
    return direction(h).y > 0 ? winding + delta(h) : winding;
  }

  std::vector<GraphEdge> edges_;
  const VertexSet& vertices_;
  std::vector<int> next_;
};

// ---- 3. The region's boundary ---------------------------------------------------------------

std::vector<std::vector<int>> boundary_loops(const PlanarGraph& graph, WindingRule rule) {
  const std::vector<int> left = graph.left_windings();
  const auto inside = [&](int h) {
    return winding_inside(rule, left[static_cast<std::size_t>(h)]);
  };
  const auto on_boundary = [&](int h) { return inside(h) && !inside(PlanarGraph::twin(h)); };
  std::vector<char> seen(static_cast<std::size_t>(graph.half_edges()), 0);
  std::vector<std::vector<int>> loops;
  for (int start = 0; start < graph.half_edges(); ++start) {
    if (!on_boundary(start) || seen[static_cast<std::size_t>(start)]) continue;
    std::vector<int>& loop = loops.emplace_back();
    int h = start;
    do {
      seen[static_cast<std::size_t>(h)] = 1;
      loop.push_back(graph.origin(h));
      // Clockwise around h's end, from h's twin, to the first edge with the region on its left
      // and outside on its right: the edges passed have the region on both sides.
      int g = graph.next(h);
      while (!on_boundary(g)) g = graph.next(PlanarGraph::twin(g));
      h = g;
    } while (h != start);
  }
  return loops;
}

double loop_area(const std::vector<int>& loop, const VertexSet& vertices) {
  double twice = 0;
  for (std::size_t k = 0; k < loop.size(); ++k)
    twice += cross(vertices.position(loop[k]), vertices.position(loop[(k + 1) % loop.size()]));
  return twice / 2;
}

// Whether p lies inside the loop (crossings of a ray to +x, counted at edges' lower ends).
bool loop_contains(const std::vector<int>& loop, const VertexSet& vertices, dvec2 p) {
  bool in = false;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    dvec2 lower = vertices.position(loop[k]),
          upper = vertices.position(loop[(k + 1) % loop.size()]);
    if (lower.y > upper.y) std::swap(lower, upper);
    if (lower.y <= p.y && p.y < upper.y && orient(lower, upper, p) > 0) in = !in;
  }
  return in;
}

// ---- 4. Ear clipping ------------------------------------------------------------------------

// A loop as a ring of nodes; `boundary` marks the edge from a node to its next.
class EarClipper {
 public:
  EarClipper(const VertexSet& vertices, PolygonTessellation& out)
      : vertices_(vertices), out_(out) {}

  // The outer loop and the holes inside it, as one region.
  void triangulate(const std::vector<int>& outer, std::vector<const std::vector<int>*> holes) {
    nodes_.clear();
    int ring = add_ring(outer);
    // Holes whose rightmost vertex is furthest right first: a ray to +x from a hole's rightmost
    // vertex then meets only the loop the earlier holes have joined.
    std::vector<std::pair<int, double>> starts;
    for (const std::vector<int>* hole : holes) {
      const int first = add_ring(*hole);
      int right = first;
      for (int n = next(first); n != first; n = next(n))
        if (pos(n).x > pos(right).x || (pos(n).x == pos(right).x && pos(n).y < pos(right).y))
          right = n;
      starts.emplace_back(right, pos(right).x);
    }
    std::sort(starts.begin(), starts.end(), [](auto& a, auto& b) { return a.second > b.second; });
    for (const auto& [m, x] : starts)
      if (const int p = bridge_end(ring, m); p >= 0) ring = join(p, m);
    clip(ring);
  }

 private:
  struct Node {
    int vertex;
    int prev, next;
    bool boundary;
  };

  dvec2 pos(int n) const { return vertices_.position(nodes_[static_cast<std::size_t>(n)].vertex); }
  int next(int n) const { return nodes_[static_cast<std::size_t>(n)].next; }
  int prev(int n) const { return nodes_[static_cast<std::size_t>(n)].prev; }
  Node& node(int n) { return nodes_[static_cast<std::size_t>(n)]; }

  int add_ring(const std::vector<int>& loop) {
    const int first = static_cast<int>(nodes_.size());
    const int m = static_cast<int>(loop.size());
    for (int k = 0; k < m; ++k)
      nodes_.push_back(
          {loop[static_cast<std::size_t>(k)], first + (k + m - 1) % m, first + (k + 1) % m, true});
    return first;
  }

  bool reflex(int n) const { return orient(pos(prev(n)), pos(n), pos(next(n))) <= 0; }

  // How far inside the region's wedge at node n the direction towards p lies: the sine of the
  // angle from the nearer side of the wedge, negative outside it.
  double wedge_margin(int n, dvec2 p) const {
    const dvec2 a = pos(prev(n)), b = pos(n), c = pos(next(n));
    const auto sine = [](dvec2 from, dvec2 to, dvec2 q) {
      const double s = glm::length(to - from) * glm::length(q - from);
      return s > 0 ? orient(from, to, q) / s : 0.0;
    };
    const double after = sine(b, c, p), before = -sine(b, a, p);
    return orient(a, b, c) > 0 ? std::min(after, before) : std::max(after, before);
  }

  // The node of the ring to bridge the hole's rightmost node m to, or −1.
  int bridge_end(int ring, int m) const {
    const dvec2 hm = pos(m);
    double best_x = std::numeric_limits<double>::infinity();
    int candidate = -1;
    int n = ring;
    do {
      const dvec2 p = pos(n), q = pos(next(n));
      if (p.y != q.y && std::min(p.y, q.y) <= hm.y && hm.y <= std::max(p.y, q.y)) {
        const double x = p.x + (hm.y - p.y) * (q.x - p.x) / (q.y - p.y);
        if (x >= hm.x && x < best_x) {
          best_x = x;
          // The end the ray passes through, or else the edge's end further along it.
          candidate = p.y == hm.y ? n : q.y == hm.y ? next(n) : p.x > q.x ? n : next(n);
        }
      }
      n = next(n);
    } while (n != ring);
    if (candidate < 0) return -1;
    const dvec2 hit(best_x, hm.y);
    // A reflex vertex inside the triangle (m, hit, candidate) would block the bridge: take the
    // one nearest the ray's direction instead.
    if (!(hit == pos(candidate))) {
      const dvec2 c = pos(candidate);
      const bool ccw = orient(hm, hit, c) > 0;
      double best_tan = std::numeric_limits<double>::infinity();
      int chosen = candidate;
      n = ring;
      do {
        const dvec2 p = pos(n);
        if (p.x >= hm.x && reflex(n) && !(p == c)) {
          const double s1 = orient(hm, hit, p), s2 = orient(hit, c, p), s3 = orient(c, hm, p);
          const bool in = ccw ? (s1 >= 0 && s2 >= 0 && s3 >= 0) : (s1 <= 0 && s2 <= 0 && s3 <= 0);
          if (in && p.x > hm.x) {
            const double tan = std::abs(p.y - hm.y) / (p.x - hm.x);
            if ((tan < best_tan || (tan == best_tan && p.x < pos(chosen).x)) &&
                wedge_margin(n, hm) >= 0) {
              best_tan = tan;
              chosen = n;
            }
          }
        }
        n = next(n);
      } while (n != ring);
      candidate = chosen;
    }
    // A vertex on the bridge itself (edges along one line) is the nearer end: bridging past it
    // would lay the bridge over the edges through it.
    {
      const dvec2 far = pos(candidate);
      const double tolerance = 1e-12 * glm::dot(far - hm, far - hm);
      double nearest = glm::dot(far - hm, far - hm);
      n = ring;
      do {
        const dvec2 p = pos(n);
        if (std::abs(orient(hm, far, p)) <= tolerance && strictly_between(hm, far, p) &&
            glm::dot(p - hm, p - hm) < nearest) {
          nearest = glm::dot(p - hm, p - hm);
          candidate = n;
        }
        n = next(n);
      } while (n != ring);
    }
    // Of several nodes at the chosen position (a vertex the loop passes more than once), the one
    // whose wedge holds the bridge best.
    const dvec2 end = pos(candidate);
    double best_margin = wedge_margin(candidate, hm);
    n = ring;
    do {
      if (pos(n) == end && n != candidate)
        if (const double margin = wedge_margin(n, hm); margin > best_margin) {
          best_margin = margin;
          candidate = n;
        }
      n = next(n);
    } while (n != ring);
    return candidate;
  }

  // Splices the hole's ring into the outer one by the bridge p → m and its way back, which
  // duplicates both ends: ... p → m → (the hole) → m′ → p′ → (p's old next) ...
  int join(int p, int m) {
    const int p_next = next(p), m_prev = prev(m);
    const bool p_boundary = node(p).boundary;
    const int m2 = static_cast<int>(nodes_.size());
    nodes_.push_back({node(m).vertex, m_prev, m2 + 1, false});
    nodes_.push_back({node(p).vertex, m2, p_next, p_boundary});
    node(m_prev).next = m2;
    node(p_next).prev = m2 + 1;
    node(p).next = m;
    node(p).boundary = false;
    node(m).prev = p;
    return p;
  }

  // Corner b is an ear when it is convex and no other node lies inside its triangle or on the
  // diagonal that would cut it off. (In exact arithmetic only reflex nodes could; every node is
  // tested, since a crossing computed a hair off a line can land either side of it.)
  bool is_ear(int b) const {
    const int a = prev(b), c = next(b);
    const dvec2 pa = pos(a), pb = pos(b), pc = pos(c);
    if (orient(pa, pb, pc) <= 0) return false;
    const double on_diagonal = -1e-12 * glm::dot(pc - pa, pc - pa);
    for (int n = next(c); n != a; n = next(n)) {
      const dvec2 p = pos(n);
      if (p == pa || p == pb || p == pc) continue;
      if (orient(pa, pb, p) > 0 && orient(pb, pc, p) > 0 && orient(pc, pa, p) >= on_diagonal)
        return false;
    }
    return true;
  }

  void emit(int b, int remaining) {
    const int a = prev(b), c = next(b);
    out_.triangles.push_back({node(a).vertex, node(b).vertex, node(c).vertex});
    out_.boundary_edges.push_back(
        {node(a).boundary, node(b).boundary, remaining == 3 && node(c).boundary});
  }
  // Takes node b out of the ring; the edge that replaces its two is a diagonal, or, when b lay
  // straight between its neighbours, the two edges' union.
  void unlink(int b, bool boundary) {
    const int a = prev(b), c = next(b);
    node(a).next = c;
    node(c).prev = a;
    node(a).boundary = boundary;
  }

  void clip(int start) {
    int remaining = 1;
    for (int n = next(start); n != start; n = next(n)) ++remaining;
    int ear = start, stop = start;
    while (remaining > 2) {
      if (is_ear(ear)) {
        emit(ear, remaining);
        const int c = next(ear);
        unlink(ear, false);
        --remaining;
        ear = stop = next(c);
        continue;
      }
      ear = next(ear);
      if (ear != stop) continue;
      // A full turn without an ear: the ring has degenerate corners (a vertex straight between
      // its neighbours, a spike, a repeated position). Drop one; failing that, clip the first
      // convex corner anyway.
      int n = ear;
      bool dropped = false;
      do {
        const int a = prev(n), c = next(n);
        if (orient(pos(a), pos(n), pos(c)) == 0) {
          const bool straight = glm::dot(pos(n) - pos(a), pos(c) - pos(n)) > 0;
          unlink(n, straight && node(a).boundary && node(n).boundary);
          --remaining;
          ear = stop = c;
          dropped = true;
          break;
        }
        n = next(n);
      } while (n != ear);
      if (dropped) continue;
      do {
        if (!reflex(n)) break;
        n = next(n);
      } while (n != ear);
      if (reflex(n)) return;
      emit(n, remaining);
      unlink(n, false);
      --remaining;
      ear = stop = next(prev(n));
    }
  }

  const VertexSet& vertices_;
  PolygonTessellation& out_;
  std::vector<Node> nodes_;
};

}  // namespace

PolygonTessellation tessellate_polygon(std::span<const dvec2> points,
                                       std::span<const int> contour_sizes, WindingRule rule) {
  long total = 0;
  for (const int size : contour_sizes) {
    if (size < 0) throw_invalid_argument("contour size", size, "must not be negative");
    total += size;
  }
  if (total != static_cast<long>(points.size()))
    throw_invalid_argument("contour sizes", total,
                           str_cat("must add up to the ", points.size(), " points"));
  for (const dvec2& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw_invalid_argument("point", str_cat(p.x, ", ", p.y), "must be finite");

  PolygonTessellation out;
  VertexSet vertices(points, out);
  const PlanarGraph graph(arrangement(contour_sizes, vertices), vertices);
  out.contours = boundary_loops(graph, rule);

  // Each hole goes to the smallest outer loop around it.
  std::vector<double> areas;
  for (const std::vector<int>& loop : out.contours) areas.push_back(loop_area(loop, vertices));
  std::vector<std::vector<const std::vector<int>*>> holes(out.contours.size());
  for (std::size_t h = 0; h < out.contours.size(); ++h) {
    if (areas[h] >= 0) continue;
    const std::vector<int>& hole = out.contours[h];
    std::size_t best = out.contours.size();
    for (std::size_t o = 0; o < out.contours.size(); ++o) {
      if (areas[o] <= 0 || (best < out.contours.size() && areas[o] >= areas[best])) continue;
      const std::vector<int>& outer = out.contours[o];
      // A vertex of the hole's that is not on the outer loop tells.
      const auto off = std::find_if(hole.begin(), hole.end(), [&](int v) {
        return std::find(outer.begin(), outer.end(), v) == outer.end();
      });
      const dvec2 probe = off != hole.end()
                              ? vertices.position(*off)
                              : 0.5 * (vertices.position(hole[0]) + vertices.position(hole[1]));
      if (loop_contains(outer, vertices, probe)) best = o;
    }
    if (best < out.contours.size()) holes[best].push_back(&hole);
  }
  EarClipper clipper(vertices, out);
  for (std::size_t o = 0; o < out.contours.size(); ++o)
    if (areas[o] > 0) clipper.triangulate(out.contours[o], holes[o]);
  return out;
}

}  // namespace facet::geom
