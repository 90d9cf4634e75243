// Depth sort, Newell–Newell–Sancha (depth_sort.hpp).
#include "facet/hsr/depth_sort.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <glm/geometric.hpp>

#include "facet/hsr/bsp_tree.hpp"

namespace facet::hsr {
namespace {

using Extents = PolygonBounds;

// The plane oriented so that the viewer's side (z → −∞) is positive; `edge_on` when the plane
// contains the view direction (no near or far side).
struct ViewPlane {
  glm::dvec3 n{0};
  double d = 0;
  bool edge_on = true;
};

ViewPlane view_plane(const ScreenPolygon& p) {
  auto [n, d] = polygon_plane(p);
  ViewPlane v{n, d, n.z == 0};
  if (n.z > 0) {
    v.n = -n;
    v.d = -d;
  }
  return v;
}

// Every vertex of `a` on the given side of the plane (or in it): +1 near, −1 far.
bool wholly_on(const ScreenPolygon& a, const ViewPlane& plane, int side) {
  if (plane.edge_on) return false;
  for (const glm::dvec3& v : a.vertices)
    if (plane_side(plane.n, plane.d, v) == -side) return false;
  return true;
}

bool crosses(const ScreenPolygon& a, const ViewPlane& plane) {
  bool front = false, back = false;
  for (const glm::dvec3& v : a.vertices) {
    const int s = plane_side(plane.n, plane.d, v);
    front = front || s > 0;
    back = back || s < 0;
  }
  return front && back;
}

// Polygons by the grid cells their window rectangles touch, so that a polygon's neighbours are
// found without a scan of the list.
class CellGrid {
 public:
  explicit CellGrid(const std::vector<Extents>& ext) {
    x0_ = y0_ = 1e300;
    double x1 = -1e300, y1 = -1e300;
    for (const Extents& e : ext) {
      x0_ = std::min(x0_, e.x0);
      y0_ = std::min(y0_, e.y0);
      x1 = std::max(x1, e.x1);
      y1 = std::max(y1, e.y1);
    }
    side_ = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(ext.size()))), 1, 256);
    if (ext.empty()) x0_ = y0_ = x1 = y1 = 0;
    cell_w_ = std::max((x1 - x0_) / side_, 1e-9);
    cell_h_ = std::max((y1 - y0_) / side_, 1e-9);
    cells_.resize(static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_));
    for (std::uint32_t i = 0; i < ext.size(); ++i) insert(i, ext[i]);
  }
  void insert(std::uint32_t id, const Extents& e) {
    visit(e, [&](std::vector<std::uint32_t>& cell) { cell.push_back(id); });
  }
  template <typename F>
  void for_each_near(const Extents& e, F&& f) {
    visit(e, [&](std::vector<std::uint32_t>& cell) {
      for (std::uint32_t id : cell) f(id);
    });
  }

 private:
  template <typename F>
  void visit(const Extents& e, F&& f) {
    const auto column = [&](double x) {
      return std::clamp(static_cast<int>((x - x0_) / cell_w_), 0, side_ - 1);
    };
    const auto row = [&](double y) {
      return std::clamp(static_cast<int>((y - y0_) / cell_h_), 0, side_ - 1);
    };
    for (int cy = row(e.y0); cy <= row(e.y1); ++cy)
      for (int cx = column(e.x0); cx <= column(e.x1); ++cx)
        f(cells_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(side_) +
                 static_cast<std::size_t>(cx)]);
  }

  double x0_, y0_, cell_w_ = 1, cell_h_ = 1;
  int side_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace

std::string_view to_string(DepthSortTest test) {
  switch (test) {
    case DepthSortTest::kDepthExtents:
      return "z extents disjoint";
    case DepthSortTest::kXExtents:
      return "x extents disjoint";
    case DepthSortTest::kYExtents:
      return "y extents disjoint";
    case DepthSortTest::kPBehindQPlane:
      return "P behind Q's plane";
    case DepthSortTest::kQFrontOfPPlane:
      return "Q in front of P's plane";
    case DepthSortTest::kProjections:
      return "projections disjoint";
    case DepthSortTest::kNone:
      return "none";
  }
  return "";
}

bool projections_overlap(const ScreenPolygon& a, const ScreenPolygon& b) noexcept {
  // Separated if some edge of either polygon has the other wholly on its outside (or on it).
  const auto separated_by_edges_of = [](const ScreenPolygon& p, const ScreenPolygon& q) {
    const double orientation = signed_area(p) > 0 ? 1 : -1;
    for (std::size_t k = 0; k < p.vertices.size(); ++k) {
      const glm::dvec3 &s = p.vertices[k], &e = p.vertices[(k + 1) % p.vertices.size()];
      bool all_outside = true;
      for (const glm::dvec3& v : q.vertices) {
        const double f = orientation * ((e.x - s.x) * (v.y - s.y) - (e.y - s.y) * (v.x - s.x));
        if (f > 0) {
          all_outside = false;
          break;
        }
      }
      if (all_outside) return true;
    }
    return false;
  };
  return !separated_by_edges_of(a, b) && !separated_by_edges_of(b, a);
}

DepthSortResult depth_sort(std::span<const ScreenPolygon> input, bool trace) {
  DepthSortResult r;
  r.polygons.assign(input.begin(), input.end());
  std::vector<Extents> ext;
  std::vector<ViewPlane> planes;
  std::vector<bool> marked;
  const auto add = [&](ScreenPolygon p) {
    ext.push_back(bounds_of(p));
    planes.push_back(view_plane(p));
    marked.push_back(false);
    r.polygons.push_back(std::move(p));
    return static_cast<std::uint32_t>(r.polygons.size() - 1);
  };
  for (const ScreenPolygon& p : input) {
    ext.push_back(bounds_of(p));
    planes.push_back(view_plane(p));
    marked.push_back(false);
  }
  // The list: the unmoved polygons by farthest depth (of equal depths the later source first, so
  // that coplanar overlaps end with the earlier on top, as in the z-buffer), and the moved ones
  // ahead of them, the last moved first.
  using Key = std::pair<double, std::uint32_t>;  // (farthest depth, source)
  std::multimap<Key, std::uint32_t, std::greater<>> sorted;
  const auto key = [&](std::uint32_t id) { return Key{ext[id].z1, r.polygons[id].source}; };
  for (std::uint32_t i = 0; i < input.size(); ++i) sorted.emplace(key(i), i);
  std::vector<std::uint32_t> moved;
  std::vector<bool> alive(r.polygons.size(), true);
  std::vector<std::uint64_t> seen(r.polygons.size(), 0);
  std::uint64_t stamp = 0;
  CellGrid grid(ext);
  const auto event = [&](DepthSortEvent::Kind kind, std::uint32_t p, std::uint32_t q,
                         DepthSortTest t, std::uint32_t split = 0) {
    if (trace) r.events.push_back({kind, p, q, t, split});
  };
  const auto remove = [&](std::uint32_t id) {
    alive[id] = false;
    if (marked[id]) {
      moved.erase(std::find(moved.begin(), moved.end(), id));
      return;
    }
    for (auto it = sorted.lower_bound(key(id)); it != sorted.end() && it->first == key(id); ++it) {
      if (it->second == id) {
        sorted.erase(it);
        return;
      }
    }
  };
  const auto insert_piece = [&](ScreenPolygon piece) {
    if (piece.vertices.empty()) return;
    const std::uint32_t id = add(std::move(piece));
    sorted.emplace(key(id), id);
    alive.push_back(true);
    seen.push_back(0);
    grid.insert(id, ext[id]);
  };
  while (!moved.empty() || !sorted.empty()) {
    const std::uint32_t p = moved.empty() ? sorted.begin()->second : moved.back();
    const Extents& pe = ext[p];
    // The candidates: the polygons still to paint whose depth extent overlaps P's and whose
    // window rectangle shares a grid cell with P's (the others the x or y test would clear),
    // moved ones first, then in the list's order.
    std::vector<std::uint32_t> candidates;
    ++stamp;
    grid.for_each_near(pe, [&](std::uint32_t q) {
      if (q == p || !alive[q] || seen[q] == stamp) return;
      seen[q] = stamp;
      const Extents& qe = ext[q];
      if (qe.z1 > pe.z0 && qe.z0 < pe.z1) candidates.push_back(q);
    });
    std::sort(candidates.begin(), candidates.end(), [&](std::uint32_t a, std::uint32_t b) -> bool {
      if (marked[a] != marked[b]) return marked[a];
      return key(a) > key(b) || (key(a) == key(b) && a < b);
    });
    bool resolved = true;
    for (std::uint32_t q : candidates) {
      const Extents& qe = ext[q];
      DepthSortTest cleared = DepthSortTest::kNone;
      if (qe.z1 <= pe.z0 || qe.z0 >= pe.z1)
        cleared = DepthSortTest::kDepthExtents;
      else if (qe.x1 <= pe.x0 || qe.x0 >= pe.x1)
        cleared = DepthSortTest::kXExtents;
      else if (qe.y1 <= pe.y0 || qe.y0 >= pe.y1)
        cleared = DepthSortTest::kYExtents;
      else if (wholly_on(r.polygons[p], planes[q], -1))
        cleared = DepthSortTest::kPBehindQPlane;
      else if (wholly_on(r.polygons[q], planes[p], +1))
        cleared = DepthSortTest::kQFrontOfPPlane;
      else if (!projections_overlap(r.polygons[p], r.polygons[q]))
        cleared = DepthSortTest::kProjections;
      if (cleared != DepthSortTest::kNone) {
        event(DepthSortEvent::Kind::kCleared, p, q, cleared);
        continue;
      }
      // P may obscure Q. Q can go first if it lies behind P's plane or P in front of Q's.
      const bool q_first =
          wholly_on(r.polygons[q], planes[p], -1) || wholly_on(r.polygons[p], planes[q], +1);
      if (q_first && !marked[q]) {
        remove(q);
        marked[q] = true;
        moved.push_back(q);
        ++r.moves;
        event(DepthSortEvent::Kind::kMoved, p, q, DepthSortTest::kNone);
        resolved = false;
        break;
      }
      // A cycle (Q was moved ahead before), or P and Q pass through each other: cut P by Q's
      // plane or Q by P's; failing that, either by the plane of another polygon moved in the
      // cycle.
      std::uint32_t cut = p;
      const ViewPlane* by = nullptr;
      const auto try_cut = [&](std::uint32_t polygon, std::uint32_t plane) {
        if (by || !crosses(r.polygons[polygon], planes[plane])) return;
        cut = polygon;
        by = &planes[plane];
      };
      try_cut(p, q);
      try_cut(q, p);
      for (std::uint32_t m : moved) {
        if (m == p || m == q) continue;
        try_cut(p, m);
        try_cut(q, m);
      }
      if (!by) break;  // nothing to cut: P is painted as it stands
      ScreenPolygon front, back;
      split_polygon(r.polygons[cut], by->n, by->d, front, back);
      remove(cut);
      ++r.splits;
      event(DepthSortEvent::Kind::kSplit, p, q, DepthSortTest::kNone, cut);
      insert_piece(std::move(front));
      insert_piece(std::move(back));
      resolved = false;
      break;
    }
    if (!resolved) continue;
    remove(p);
    alive[p] = false;
    r.order.push_back(p);
    event(DepthSortEvent::Kind::kPainted, p, p, DepthSortTest::kNone);
  }
  return r;
}

}  // namespace facet::hsr
