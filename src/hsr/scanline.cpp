// Scan-line hidden-surface removal (scanline.hpp).
#include "facet/hsr/scanline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/vec2.hpp>

#include "facet/hsr/frame.hpp"
#include "facet/hsr/polygon_fill.hpp"

namespace facet::hsr {
namespace {

// An edge of the edge table: the rows whose centre lines it crosses, its polygon, its ends.
struct TableEdge {
  int first_row, last_row;
  std::uint32_t polygon;
  glm::dvec2 a, b;
  double x_at(double y) const { return a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x); }
};

// The first and last pixel of row y whose centres the polygon covers, given where the row's
// centre line enters and leaves it, settled by the fill rule itself (first > last for none).
std::pair<int, int> settle_span(const ScreenPolygon& p, int y, double enter, double leave,
                                int width) {
  const double yc = y + 0.5;
  int first = std::max(0, static_cast<int>(std::floor(enter - 0.5)) - 1);
  int last = std::min(width - 1, static_cast<int>(std::ceil(leave - 0.5)) + 1);
  while (first <= last && !covers(p, first + 0.5, yc)) ++first;
  while (last >= first && !covers(p, last + 0.5, yc)) --last;
  return {first, last};
}

}  // namespace

ImageRgba8 render_scanline(const HsrScene& scene, const PolygonSet& set, ScanlineStats* stats) {
  Frame frame(scene, set);
  ScanlineStats local;
  ScanlineStats& st = stats ? *stats : local;
  // The edge table: each non-horizontal edge under the first row whose centre line it reaches.
  std::vector<std::vector<TableEdge>> edge_table(
      static_cast<std::size_t>(std::max(scene.height, 0)));
  for (std::uint32_t i = 0; i < set.polygons.size(); ++i) {
    const std::vector<glm::dvec3>& v = set.polygons[i].vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
      glm::dvec2 a(v[k]), b(v[(k + 1) % v.size()]);
      if (a.y == b.y) continue;
      if (a.y > b.y) std::swap(a, b);
      // Rows y with a.y < y + ½ ≤ b.y, as the fill rule has it: a horizontal top edge on a row's
      // centre line keeps its row (its side edges reach it), a bottom one does not; a vertex on
      // the line is crossed once, or twice at a peak, or not at all at a trough.
      const int first = std::max(0, static_cast<int>(std::floor(a.y - 0.5)) + 1);
      const int last = std::min(scene.height - 1, static_cast<int>(std::floor(b.y - 0.5)));
      if (first <= last)
        edge_table[static_cast<std::size_t>(first)].push_back({first, last, i, a, b});
    }
  }
  // The active edge list, and each polygon's crossings on the current row (its in/out flag
  // flips at each).
  std::vector<TableEdge> active;
  struct Crossing {
    double x;
    std::uint32_t polygon;
  };
  std::vector<Crossing> crossings;
  std::vector<double> enter(set.polygons.size());
  std::vector<bool> inside(set.polygons.size(), false);
  struct Event {
    int x;
    std::uint32_t polygon;
    bool enter;
  };
  std::vector<Event> events;
  std::vector<std::uint32_t> in;  // polygons whose spans cover the sweep position, ascending
  for (int y = 0; y < scene.height; ++y) {
    const double yc = y + 0.5;
    for (const TableEdge& e : edge_table[static_cast<std::size_t>(y)]) active.push_back(e);
    std::erase_if(active, [&](const TableEdge& e) { return e.last_row < y; });
    crossings.clear();
    for (const TableEdge& e : active) crossings.push_back({e.x_at(yc), e.polygon});
    std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) {
      return a.x < b.x || (a.x == b.x && a.polygon < b.polygon);
    });
    // Along the row: a polygon's flag goes in at its first crossing and out at its second (a
    // convex polygon is crossed twice, or touched at a vertex); the span between is its span.
    events.clear();
    for (const Crossing& c : crossings) {
      if (!inside[c.polygon]) {
        inside[c.polygon] = true;
        enter[c.polygon] = c.x;
        continue;
      }
      inside[c.polygon] = false;
      const auto [first, last] =
          settle_span(set.polygons[c.polygon], y, enter[c.polygon], c.x, scene.width);
      if (first > last) continue;
      events.push_back({first, c.polygon, true});
      events.push_back({last + 1, c.polygon, false});
    }
    for (const Crossing& c : crossings) inside[c.polygon] = false;  // a lone touch
    std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
      return a.x < b.x || (a.x == b.x && a.enter < b.enter);
    });
    in.clear();
    for (std::size_t e = 0; e < events.size();) {
      const int x = events[e].x;
      for (; e < events.size() && events[e].x == x; ++e) {
        const std::uint32_t i = events[e].polygon;
        if (events[e].enter) {
          in.insert(std::lower_bound(in.begin(), in.end(), i), i);
        } else {
          in.erase(std::lower_bound(in.begin(), in.end(), i));
        }
      }
      const int end = e < events.size() ? events[e].x : scene.width;
      if (in.empty() || end <= x) continue;
      ++st.spans;
      for (int px = x; px < end; ++px) {
        std::uint32_t visible = in[0];
        if (in.size() > 1) {
          ++st.depth_compares;
          double best = std::numeric_limits<double>::infinity();
          for (std::uint32_t i : in) {
            const double z = set.shades[set.polygons[i].source]->depth.at(px + 0.5, y + 0.5);
            if (z < best) {
              best = z;
              visible = i;
            }
          }
        }
        frame.shade(set.polygons[visible], px, y);
      }
    }
  }
  return frame.take();
}

}  // namespace facet::hsr
