// Scan-line hidden-surface removal (scanline.hpp).
#include "facet/hsr/scanline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "facet/hsr/frame.hpp"
#include "facet/hsr/polygon_fill.hpp"

namespace facet::hsr {
namespace {

// The first and last pixel of row y whose centres the polygon covers (first > last for none),
// from where the row's centre line crosses its edges, settled by the fill rule itself.
std::pair<int, int> row_span(const ScreenPolygon& p, int y, int width) {
  const double yc = y + 0.5;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const std::size_t n = p.vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3 &a = p.vertices[k], &b = p.vertices[(k + 1) % n];
    if ((a.y - yc) * (b.y - yc) > 0) continue;  // the edge does not reach the row
    if (a.y == b.y) {
      lo = std::min({lo, a.x, b.x});
      hi = std::max({hi, a.x, b.x});
      continue;
    }
    const double x = a.x + (yc - a.y) / (b.y - a.y) * (b.x - a.x);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (!(lo <= hi)) return {1, 0};
  int first = std::max(0, static_cast<int>(std::floor(lo - 0.5)) - 1);
  int last = std::min(width - 1, static_cast<int>(std::ceil(hi - 0.5)) + 1);
  while (first <= last && !covers(p, first + 0.5, yc)) ++first;
  while (last >= first && !covers(p, last + 0.5, yc)) --last;
  return {first, last};
}

}  // namespace

ImageRgba8 render_scanline(const HsrScene& scene, const PolygonSet& set, ScanlineStats* stats) {
  Frame frame(scene, set);
  ScanlineStats local;
  ScanlineStats& st = stats ? *stats : local;
  // The polygon table: each polygon under the first row it may cover, with its last.
  std::vector<std::vector<std::uint32_t>> starting(
      static_cast<std::size_t>(std::max(scene.height, 0)));
  std::vector<int> last_row(set.polygons.size());
  for (std::uint32_t i = 0; i < set.polygons.size(); ++i) {
    double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
    for (const glm::dvec3& v : set.polygons[i].vertices) {
      y0 = std::min(y0, v.y);
      y1 = std::max(y1, v.y);
    }
    const int first = std::max(0, static_cast<int>(std::floor(y0 - 0.5)));
    last_row[i] = std::min(scene.height - 1, static_cast<int>(std::ceil(y1 - 0.5)));
    if (first <= last_row[i] && first < scene.height)
      starting[static_cast<std::size_t>(first)].push_back(i);
  }
  std::vector<std::uint32_t> active;
  struct Event {
    int x;
    std::uint32_t polygon;
    bool enter;
  };
  std::vector<Event> events;
  std::vector<std::uint32_t> in;  // polygons whose flag is "in", ascending
  for (int y = 0; y < scene.height; ++y) {
    // The active list: add those starting, drop those past their last row.
    for (std::uint32_t i : starting[static_cast<std::size_t>(y)]) active.push_back(i);
    std::erase_if(active, [&](std::uint32_t i) { return last_row[i] < y; });
    events.clear();
    for (std::uint32_t i : active) {
      const auto [first, last] = row_span(set.polygons[i], y, scene.width);
      if (first > last) continue;
      events.push_back({first, i, true});
      events.push_back({last + 1, i, false});
    }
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
