// Depth sort, Newell–Newell–Sancha (depth_sort.hpp).
#include "facet/hsr/depth_sort.hpp"

#include <algorithm>
#include <functional>
#include <map>

#include <glm/geometric.hpp>

#include "facet/hsr/bsp_tree.hpp"

namespace facet::hsr {
namespace {

struct Extents {
  double x0, x1, y0, y1, z0, z1;
};

Extents extents_of(const ScreenPolygon& p) {
  Extents e{p.vertices[0].x, p.vertices[0].x, p.vertices[0].y,
            p.vertices[0].y, p.vertices[0].z, p.vertices[0].z};
  for (const glm::dvec3& v : p.vertices) {
    e.x0 = std::min(e.x0, v.x);
    e.x1 = std::max(e.x1, v.x);
    e.y0 = std::min(e.y0, v.y);
    e.y1 = std::max(e.y1, v.y);
    e.z0 = std::min(e.z0, v.z);
    e.z1 = std::max(e.z1, v.z);
  }
  return e;
}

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
    ext.push_back(extents_of(p));
    planes.push_back(view_plane(p));
    marked.push_back(false);
    r.polygons.push_back(std::move(p));
    return static_cast<std::uint32_t>(r.polygons.size() - 1);
  };
  for (const ScreenPolygon& p : input) {
    ext.push_back(extents_of(p));
    planes.push_back(view_plane(p));
    marked.push_back(false);
  }
  // The unmoved polygons by farthest depth, and the moved ones ahead of them (the last moved
  // first).
  // Of equal farthest depths the later source first, so that coplanar overlaps end with the
  // earlier on top, as in the z-buffer.
  using Key = std::pair<double, std::uint32_t>;  // (farthest depth, source)
  std::multimap<Key, std::uint32_t, std::greater<>> sorted;
  const auto key = [&](std::uint32_t id) { return Key{ext[id].z1, r.polygons[id].source}; };
  for (std::uint32_t i = 0; i < input.size(); ++i) sorted.emplace(key(i), i);
  std::vector<std::uint32_t> moved;
  const auto event = [&](DepthSortEvent::Kind kind, std::uint32_t p, std::uint32_t q,
                         DepthSortTest t, std::uint32_t split = 0) {
    if (trace) r.events.push_back({kind, p, q, t, split});
  };
  const auto remove = [&](std::uint32_t id) {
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
  };
  while (!moved.empty() || !sorted.empty()) {
    const std::uint32_t p = moved.empty() ? sorted.begin()->second : moved.back();
    const Extents& pe = ext[p];
    // The candidates: every moved polygon, then the sorted ones while their depth overlaps.
    std::vector<std::uint32_t> candidates;
    for (std::uint32_t q : moved)
      if (q != p) candidates.push_back(q);
    for (const auto& [k, q] : sorted) {
      if (k.first <= pe.z0) break;
      if (q != p) candidates.push_back(q);
    }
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
    r.order.push_back(p);
    event(DepthSortEvent::Kind::kPainted, p, p, DepthSortTest::kNone);
  }
  return r;
}

}  // namespace facet::hsr
