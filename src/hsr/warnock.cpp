// Warnock's area subdivision (warnock.hpp).
#include "facet/hsr/warnock.hpp"

#include <algorithm>
#include <limits>

#include "facet/hsr/frame.hpp"
#include "facet/hsr/polygon_fill.hpp"

namespace facet::hsr {
namespace {

enum class Relation { kDisjoint, kInside, kIntersecting, kSurrounding };

struct Rect {
  double x0, y0, x1, y1;  // the hull of the area's pixel centres
};

Relation relate(const ScreenPolygon& p, const Rect& r) {
  const PolygonBounds box = bounds_of(p);
  if (box.x1 < r.x0 || box.x0 > r.x1 || box.y1 < r.y0 || box.y0 > r.y1) return Relation::kDisjoint;
  // An edge with the whole rectangle strictly outside separates them.
  const double o = signed_area(p) > 0 ? 1 : -1;
  const double cx[4] = {r.x0, r.x1, r.x1, r.x0}, cy[4] = {r.y0, r.y0, r.y1, r.y1};
  for (std::size_t k = 0; k < p.vertices.size(); ++k) {
    const glm::dvec3 &a = p.vertices[k], &b = p.vertices[(k + 1) % p.vertices.size()];
    bool outside = true;
    for (int c = 0; c < 4 && outside; ++c)
      outside = o * ((b.x - a.x) * (cy[c] - a.y) - (b.y - a.y) * (cx[c] - a.x)) < 0;
    if (outside) return Relation::kDisjoint;
  }
  // Surrounding: every corner strictly inside every edge (so every centre is covered, whatever
  // the rule on edges).
  bool all_in = true;
  for (std::size_t k = 0; k < p.vertices.size() && all_in; ++k) {
    const glm::dvec3 &a = p.vertices[k], &b = p.vertices[(k + 1) % p.vertices.size()];
    for (int c = 0; c < 4 && all_in; ++c)
      all_in = o * ((b.x - a.x) * (cy[c] - a.y) - (b.y - a.y) * (cx[c] - a.x)) > 0;
  }
  if (all_in) return Relation::kSurrounding;
  if (box.x0 >= r.x0 && box.x1 <= r.x1 && box.y0 >= r.y0 && box.y1 <= r.y1)
    return Relation::kInside;
  return Relation::kIntersecting;
}

double plane_min(const Plane2& z, const Rect& r) {
  return std::min({z.at(r.x0, r.y0), z.at(r.x1, r.y0), z.at(r.x0, r.y1), z.at(r.x1, r.y1)});
}
double plane_max(const Plane2& z, const Rect& r) {
  return std::max({z.at(r.x0, r.y0), z.at(r.x1, r.y0), z.at(r.x0, r.y1), z.at(r.x1, r.y1)});
}

}  // namespace

std::string_view to_string(WarnockDecision d) {
  switch (d) {
    case WarnockDecision::kEmpty:
      return "empty";
    case WarnockDecision::kSingle:
      return "single";
    case WarnockDecision::kSurrounding:
      return "surrounding";
    case WarnockDecision::kNearest:
      return "nearest surrounding";
    case WarnockDecision::kSubdivided:
      return "subdivided";
    case WarnockDecision::kPixel:
      return "pixel";
  }
  return "";
}

WarnockResult render_warnock(const HsrScene& scene, const PolygonSet& set, bool keep_areas) {
  Frame frame(scene, set);
  WarnockResult out;
  struct Work {
    int x0, y0, x1, y1, depth;
    std::vector<std::uint32_t> candidates;  // polygons not disjoint from the parent
  };
  std::vector<std::uint32_t> all(set.polygons.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<Work> stack;
  if (scene.width > 0 && scene.height > 0)
    stack.push_back({0, 0, scene.width, scene.height, 0, std::move(all)});
  const auto record = [&](const Work& w, WarnockDecision d, int polygon) {
    if (keep_areas) out.areas.push_back({w.x0, w.y0, w.x1, w.y1, d, polygon, w.depth});
  };
  while (!stack.empty()) {
    Work w = std::move(stack.back());
    stack.pop_back();
    const Rect r{w.x0 + 0.5, w.y0 + 0.5, w.x1 - 0.5, w.y1 - 0.5};
    std::vector<std::uint32_t> live;
    std::vector<Relation> relation;
    for (std::uint32_t i : w.candidates) {
      const Relation rel = relate(set.polygons[i], r);
      if (rel == Relation::kDisjoint) continue;
      live.push_back(i);
      relation.push_back(rel);
    }
    if (live.empty()) {
      record(w, WarnockDecision::kEmpty, -1);  // (a): the frame already holds the background
      continue;
    }
    const auto fill_area = [&](std::uint32_t i) {
      for (int y = w.y0; y < w.y1; ++y)
        for (int x = w.x0; x < w.x1; ++x) frame.shade(set.polygons[i], x, y);
    };
    if (live.size() == 1) {
      const std::uint32_t i = live[0];
      if (relation[0] == Relation::kSurrounding) {
        fill_area(i);  // (c)
        record(w, WarnockDecision::kSurrounding, static_cast<int>(i));
      } else {
        // (b): the one polygon's pixels within the area.
        for (int y = w.y0; y < w.y1; ++y)
          for (int x = w.x0; x < w.x1; ++x)
            if (covers(set.polygons[i], x + 0.5, y + 0.5)) frame.shade(set.polygons[i], x, y);
        record(w, WarnockDecision::kSingle, static_cast<int>(i));
      }
      continue;
    }
    // (d): a surrounding polygon wholly nearer than every other over the area.
    int nearest = -1;
    for (std::size_t k = 0; k < live.size() && nearest < 0; ++k) {
      if (relation[k] != Relation::kSurrounding) continue;
      const double far = plane_max(set.shades[set.polygons[live[k]].source]->depth, r);
      bool in_front = true;
      for (std::size_t m = 0; m < live.size() && in_front; ++m) {
        if (m == k) continue;
        const double near = plane_min(set.shades[set.polygons[live[m]].source]->depth, r);
        // Ties go to the lower index, as in the z-buffer.
        in_front = far < near || (far == near && live[k] < live[m]);
      }
      if (in_front) nearest = static_cast<int>(live[k]);
    }
    if (nearest >= 0) {
      fill_area(static_cast<std::uint32_t>(nearest));
      record(w, WarnockDecision::kNearest, nearest);
      continue;
    }
    if (w.x1 - w.x0 == 1 && w.y1 - w.y0 == 1) {
      // (e) at a pixel: the polygon nearest at its centre.
      const double x = w.x0 + 0.5, y = w.y0 + 0.5;
      int best = -1;
      double best_z = std::numeric_limits<double>::infinity();
      for (std::uint32_t i : live) {
        if (!covers(set.polygons[i], x, y)) continue;
        const double z = set.shades[set.polygons[i].source]->depth.at(x, y);
        if (z < best_z) {
          best_z = z;
          best = static_cast<int>(i);
        }
      }
      if (best >= 0) frame.shade(set.polygons[static_cast<std::uint32_t>(best)], w.x0, w.y0);
      record(w, WarnockDecision::kPixel, best);
      continue;
    }
    record(w, WarnockDecision::kSubdivided, -1);
    const int mx = w.x0 + std::max(1, (w.x1 - w.x0) / 2),
              my = w.y0 + std::max(1, (w.y1 - w.y0) / 2);
    // Pushed so that they are visited bottom-left, bottom-right, top-left, top-right.
    const int xs[3] = {w.x0, mx < w.x1 ? mx : w.x1, w.x1},
              ys[3] = {w.y0, my < w.y1 ? my : w.y1, w.y1};
    for (int qy = 1; qy >= 0; --qy) {
      for (int qx = 1; qx >= 0; --qx) {
        if (xs[qx] == xs[qx + 1] || ys[qy] == ys[qy + 1]) continue;
        stack.push_back({xs[qx], ys[qy], xs[qx + 1], ys[qy + 1], w.depth + 1, live});
      }
    }
  }
  out.image = frame.take();
  return out;
}

void draw_subdivision(ImageRgba8& image, const std::vector<WarnockArea>& areas) {
  for (const WarnockArea& a : areas) {
    if (a.decision == WarnockDecision::kSubdivided || a.decision == WarnockDecision::kPixel)
      continue;
    const Rgba8 c = a.decision == WarnockDecision::kEmpty         ? Rgba8{90, 90, 90, 255}
                    : a.decision == WarnockDecision::kSingle      ? Rgba8{255, 220, 0, 255}
                    : a.decision == WarnockDecision::kSurrounding ? Rgba8{0, 200, 255, 255}
                                                                  : Rgba8{255, 64, 160, 255};
    for (int x = a.x0; x < a.x1; ++x) {
      image(x, a.y0) = c;
      image(x, a.y1 - 1) = c;
    }
    for (int y = a.y0; y < a.y1; ++y) {
      image(a.x0, y) = c;
      image(a.x1 - 1, y) = c;
    }
  }
}

}  // namespace facet::hsr
