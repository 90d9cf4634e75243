// The edge table, the active edge list, and the span generation of scan-line polygon fill.
#include "facet/raster/polygon_fill.hpp"

#include <algorithm>
#include <cmath>

#include "facet/core/error.hpp"
#include "facet/core/rounding.hpp"

namespace facet::raster {
namespace {

struct Edge {
  double ymin, ymax;  // ymin < ymax
  double x0, y0;      // the lower endpoint
  double dxdy;        // inverse slope
  int direction;      // +1 if the edge goes up, −1 if down (for winding)

  double x_at(double y) const noexcept { return x0 + (y - y0) * dxdy; }
};

void add_edges(std::span<const glm::dvec2> p, std::vector<Edge>& edges) {
  if (p.size() < 3) return;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()];
    if (a.y == b.y) continue;  // horizontal edges never cross a scan line's centre
    const bool up = b.y > a.y;
    const glm::dvec2 lo = up ? a : b, hi = up ? b : a;
    edges.push_back({lo.y, hi.y, lo.x, lo.y, (hi.x - lo.x) / (hi.y - lo.y), up ? 1 : -1});
  }
}

std::vector<Edge> edge_table(std::span<const Contour> contours) {
  std::vector<Edge> edges;
  for (const Contour& c : contours) add_edges(c, edges);
  std::ranges::sort(edges, [](const Edge& e, const Edge& f) { return e.ymin < f.ymin; });
  return edges;
}

bool is_convex(std::span<const glm::dvec2> p) {
  int sign = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()], c = p[(i + 2) % p.size()];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (cross == 0) continue;
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  // Turning the same way at every vertex is not enough (a pentagram does); the y extent must
  // also be crossed only twice, which holds when the vertices' y go up and down once.
  int changes = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double d0 = p[(i + 1) % p.size()].y - p[i].y;
    const double d1 = p[(i + 2) % p.size()].y - p[(i + 1) % p.size()].y;
    if (d0 != 0 && d1 != 0 && (d0 > 0) != (d1 > 0)) ++changes;
  }
  return sign != 0 && changes <= 2;
}

// ⌈v⌉ clamped to [0, limit].
int ceil_clamped(double v, int limit) noexcept {
  return ceil_to_int(std::clamp(v, 0.0, double(limit)));
}

// Pixels whose centre x + ½ lies in [xl, xr).
void emit(int y, double xl, double xr, int width, std::vector<Span>& spans) {
  const int x0 = ceil_clamped(xl - 0.5, width), x1 = ceil_clamped(xr - 0.5, width);
  if (x1 > x0) spans.push_back({y, x0, x1});
}

struct Crossing {
  double x;
  int direction;
};

// The scan-line fill of the edges of `contours`; `convex` selects the two-crossing fast path.
// The active edge list is kept in x order: from one scan line to the next the order changes only
// where edges cross, so an insertion sort restores it in about linear time.
void scan_edges(std::span<const Contour> contours, bool convex, FillRule rule, int width,
                int height, const RowSpans& row_spans, Trace* trace) {
  const std::vector<Edge> edges = edge_table(contours);
  if (trace) {
    for (const Edge& e : edges) {
      trace_step(trace, "edge", "edge table entry: ymin, ymax, x at ymin, 1/m",
                 {{"ymin", e.ymin},
                  {"ymax", e.ymax},
                  {"x", e.x0},
                  {"1/m", e.dxdy},
                  {"dir", double(e.direction)}});
    }
  }
  if (edges.empty()) return;
  double ymin = edges.front().ymin, ymax = ymin;
  for (const Edge& e : edges) ymax = std::max(ymax, e.ymax);
  // Rows whose centre y + ½ lies in [ymin, ymax), clamped to the canvas.
  const int row0 = ceil_clamped(ymin - 0.5, height);
  const int row1 = ceil_clamped(ymax - 0.5, height);
  trace_step(trace, "scan",
             convex ? "convex: two crossings per scan line" : "general: sort the active edges",
             {{"first row", double(row0)}, {"rows", double(row1 - row0)}});

  std::vector<const Edge*> active;
  std::size_t next = 0;
  std::vector<Crossing> xs;
  std::vector<Span> spans;
  for (int y = row0; y < row1; ++y) {
    const double yc = y + 0.5;
    // The active edge list: add edges that start at or below yc, drop those that end.
    while (next < edges.size() && edges[next].ymin <= yc) active.push_back(&edges[next++]);
    std::erase_if(active, [&](const Edge* e) { return e->ymax <= yc; });
    xs.clear();
    for (const Edge* e : active) xs.push_back({e->x_at(yc), e->direction});
    if (xs.size() < 2) continue;
    spans.clear();
    if (convex && xs.size() == 2) {
      emit(y, std::min(xs[0].x, xs[1].x), std::max(xs[0].x, xs[1].x), width, spans);
    } else {
      for (std::size_t i = 1; i < xs.size(); ++i) {
        const Crossing c = xs[i];
        const Edge* e = active[i];
        std::size_t j = i;
        for (; j > 0 && xs[j - 1].x > c.x; --j) {
          xs[j] = xs[j - 1];
          active[j] = active[j - 1];
        }
        xs[j] = c;
        active[j] = e;
      }
      int winding = 0;
      for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
        winding += xs[i].direction;
        const bool in = rule == FillRule::kEvenOdd ? (i % 2 == 0) : winding != 0;
        if (in) emit(y, xs[i].x, xs[i + 1].x, width, spans);
      }
    }
    if (!spans.empty()) row_spans(y, spans);
    if (trace) {
      std::vector<TraceValue> values;
      for (std::size_t i = 0; i < xs.size(); ++i) values.push_back({str_cat("x", i + 1), xs[i].x});
      trace->step(str_cat("y = ", y), "active edge crossings at y + 0.5", std::move(values));
    }
  }
}

// The per-span callback over the per-row one.
RowSpans each_span(const std::function<void(const Span&)>& span) {
  return [&span](int, std::span<const Span> spans) {
    for (const Span& s : spans) span(s);
  };
}

}  // namespace

void fill_polygon(std::span<const glm::dvec2> polygon, FillRule rule, int width, int height,
                  const std::function<void(const Span&)>& span, Trace* trace) {
  if (polygon.size() < 3) {
    throw_invalid_argument("polygon", str_cat(polygon.size(), " vertices"), "needs at least 3");
  }
  for (glm::dvec2 v : polygon) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      throw_invalid_argument("polygon vertex", str_cat("(", v.x, ", ", v.y, ")"), "must be finite");
    }
  }
  const Contour contour(polygon.begin(), polygon.end());
  scan_edges({&contour, 1}, is_convex(polygon), rule, width, height, each_span(span), trace);
}

void fill_path(const Path& path, FillRule rule, int width, int height,
               const std::function<void(const Span&)>& span, Trace* trace) {
  fill_path_rows(path, rule, width, height, each_span(span), trace);
}

void fill_path_rows(const Path& path, FillRule rule, int width, int height,
                    const RowSpans& row_spans, Trace* trace) {
  path.check_finite();
  const auto& contours = path.contours();
  const bool convex = contours.size() == 1 && contours[0].size() >= 3 && is_convex(contours[0]);
  scan_edges(contours, convex, rule, width, height, row_spans, trace);
}

std::vector<Span> polygon_spans(std::span<const glm::dvec2> polygon, FillRule rule, int width,
                                int height, Trace* trace) {
  std::vector<Span> spans;
  fill_polygon(
      polygon, rule, width, height, [&](const Span& s) { spans.push_back(s); }, trace);
  return spans;
}

namespace {

// Calls crossed(direction) for each edge that a ray from q towards +x crosses, with the fill's
// half-open rule (ymin ≤ q.y < ymax) for vertices; direction is +1 for an upward edge.
template <typename Crossed>
void for_each_crossing(std::span<const glm::dvec2> p, glm::dvec2 q, Crossed crossed) noexcept {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()];
    const bool up = b.y > a.y;
    const glm::dvec2 lo = up ? a : b, hi = up ? b : a;
    if (lo.y <= q.y && q.y < hi.y && q.x < lo.x + (q.y - lo.y) * (hi.x - lo.x) / (hi.y - lo.y)) {
      crossed(up ? 1 : -1);
    }
  }
}

}  // namespace

int crossing_count(std::span<const glm::dvec2> p, glm::dvec2 q) noexcept {
  int n = 0;
  for_each_crossing(p, q, [&](int) { ++n; });
  return n;
}

int winding_number(std::span<const glm::dvec2> p, glm::dvec2 q) noexcept {
  int w = 0;
  for_each_crossing(p, q, [&](int direction) { w += direction; });
  return w;
}

bool inside(std::span<const glm::dvec2> polygon, glm::dvec2 p, FillRule rule) noexcept {
  return rule == FillRule::kEvenOdd ? crossing_count(polygon, p) % 2 == 1
                                    : winding_number(polygon, p) != 0;
}

}  // namespace facet::raster
