// Weiler–Atherton: intersection lists, entering/leaving classification, and the traversal.
#include "facet/clip/weiler_atherton.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/cross.hpp"
#include "facet/core/error.hpp"

namespace facet::clip {
namespace {

// One vertex of a contour's circular list: an original vertex or a crossing, which then knows
// its twin in the other polygon's lists.
struct Node {
  glm::dvec2 p;
  int next = -1;
  int twin = -1;  // crossings only
  bool crossing = false;
  bool entering = false;  // subject crossings: the subject enters the clip region here
  bool visited = false;
};

struct Crossing {
  int edge;  // index of the edge's first vertex in the flattened contour list
  double t;  // parameter along that edge
  int id;    // pairs the two halves of one crossing
};

struct Flat {
  std::vector<glm::dvec2> points;  // all contours, one after another
  std::vector<int> start, size;    // per contour
  int next(int i, int c) const { return i + 1 < start[c] + size[c] ? i + 1 : start[c]; }
};

Flat flatten(const Contours& contours) {
  Flat f;
  for (const Polygon& c : contours) {
    f.start.push_back(static_cast<int>(f.points.size()));
    f.size.push_back(static_cast<int>(c.size()));
    f.points.insert(f.points.end(), c.begin(), c.end());
  }
  return f;
}

// Orients every contour: outer ones counter-clockwise, holes clockwise (by nesting depth).
Contours normalized(const Contours& in, const char* which) {
  Contours out;
  for (const Polygon& c : in) {
    Polygon p;
    for (glm::dvec2 v : c) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
        throw_invalid_argument(which, str_cat("vertex (", v.x, ", ", v.y, ")"), "must be finite");
      }
      if (p.empty() || v != p.back()) p.push_back(v);
    }
    while (p.size() > 1 && p.front() == p.back()) p.pop_back();
    if (p.size() < 3 || signed_area(p) == 0) {
      throw Error(ErrorKind::kInvalidArgument,
                  str_cat(which, ": a contour needs 3 distinct vertices enclosing an area"));
    }
    out.push_back(std::move(p));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    int depth = 0;
    for (std::size_t j = 0; j < out.size(); ++j) {
      if (i != j && inside_contours({out[j]}, out[i][0])) ++depth;
    }
    const bool hole = depth % 2 == 1;
    if ((signed_area(out[i]) > 0) == hole) std::ranges::reverse(out[i]);
  }
  return out;
}

// All proper crossings between the edges of a and b; false if some contact is degenerate.
bool find_crossings(const Flat& a, const Flat& b, std::vector<Crossing>& ca,
                    std::vector<Crossing>& cb, double eps) {
  int id = 0;
  for (std::size_t ci = 0; ci < a.start.size(); ++ci) {
    for (int i = a.start[ci]; i < a.start[ci] + a.size[ci]; ++i) {
      const glm::dvec2 p = a.points[i], r = a.points[a.next(i, int(ci))] - p;
      for (std::size_t cj = 0; cj < b.start.size(); ++cj) {
        for (int j = b.start[cj]; j < b.start[cj] + b.size[cj]; ++j) {
          const glm::dvec2 q = b.points[j], s = b.points[b.next(j, int(cj))] - q;
          const double d = cross(r, s);
          const glm::dvec2 qp = q - p;
          if (std::abs(d) <= eps * glm::length(r) * glm::length(s)) {
            // Parallel: degenerate only if collinear and overlapping.
            if (std::abs(cross(qp, r)) <= eps * glm::length(r) * (glm::length(qp) + 1)) {
              const double rr = glm::dot(r, r);
              const double t0 = glm::dot(qp, r) / rr, t1 = glm::dot(qp + s, r) / rr;
              if (std::max(t0, t1) >= -eps && std::min(t0, t1) <= 1 + eps) return false;
            }
            continue;
          }
          const double t = cross(qp, s) / d, u = cross(qp, r) / d;
          if (t < -eps || t > 1 + eps || u < -eps || u > 1 + eps) continue;
          if (t < eps || t > 1 - eps || u < eps || u > 1 - eps) return false;  // touches a vertex
          ca.push_back({i, t, id});
          cb.push_back({j, u, id});
          ++id;
        }
      }
    }
  }
  return true;
}

// Builds the circular lists with the crossings in place; returns node indices of crossing ids.
std::vector<Node> build_list(const Flat& f, std::vector<Crossing> crossings,
                             std::vector<int>& node_of_id, std::vector<int>& contour_first) {
  std::ranges::sort(crossings, [](const Crossing& x, const Crossing& y) {
    return x.edge != y.edge ? x.edge < y.edge : x.t < y.t;
  });
  std::vector<Node> nodes;
  std::size_t k = 0;
  for (std::size_t c = 0; c < f.start.size(); ++c) {
    const int first = static_cast<int>(nodes.size());
    contour_first.push_back(first);
    for (int i = f.start[c]; i < f.start[c] + f.size[c]; ++i) {
      nodes.push_back({f.points[i]});
      const glm::dvec2 p = f.points[i], q = f.points[f.next(i, int(c))];
      for (; k < crossings.size() && crossings[k].edge == i; ++k) {
        Node n{p + crossings[k].t * (q - p)};
        n.crossing = true;
        node_of_id[crossings[k].id] = static_cast<int>(nodes.size());
        nodes.push_back(n);
      }
    }
    for (int i = first; i < static_cast<int>(nodes.size()); ++i) {
      nodes[i].next = i + 1 < static_cast<int>(nodes.size()) ? i + 1 : first;
    }
  }
  return nodes;
}

}  // namespace

bool inside_contours(const Contours& contours, glm::dvec2 p) noexcept {
  bool in = false;
  for (const Polygon& poly : contours) {
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      const glm::dvec2 a = poly[i], b = poly[j];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
        in = !in;
      }
    }
  }
  return in;
}

double contours_area(const Contours& contours) noexcept {
  double a = 0;
  for (const Polygon& p : contours) a += signed_area(p) / 2;
  return a;
}

Contours weiler_atherton(const Contours& subject_in, const Contours& clip_in, Trace* trace) {
  const Contours subject = normalized(subject_in, "subject polygon");
  Contours clip = normalized(clip_in, "clip polygon");
  double extent = 0;
  for (const Contours* cs : {&subject, static_cast<const Contours*>(&clip)})
    for (const Polygon& p : *cs)
      for (glm::dvec2 v : p) extent = std::max({extent, std::abs(v.x), std::abs(v.y)});
  extent = std::max(extent, 1e-300);

  const Flat fs = flatten(subject);
  Flat fc = flatten(clip);
  std::vector<Crossing> cs, cc;
  const double eps = 1e-12;
  int attempt = 0;
  while (!find_crossings(fs, fc, cs, cc, eps)) {
    // A degenerate contact: shift the clip polygon by a tiny step in an irrational direction.
    if (++attempt > 8) {
      throw Error(ErrorKind::kInvalidArgument,
                  "weiler-atherton: could not resolve a degenerate contact between the polygons");
    }
    cs.clear();
    cc.clear();
    const glm::dvec2 shift = extent * 1e-10 * attempt * glm::dvec2(0.7548776662, 0.5698402910);
    for (Polygon& p : clip)
      for (glm::dvec2& v : p) v += shift;
    fc = flatten(clip);
    trace_step(trace, "perturb",
               "a vertex lies on an edge or edges overlap: shift the clip polygon",
               {{"dx", shift.x}, {"dy", shift.y}});
  }
  const int n_cross = static_cast<int>(cs.size());
  trace_step(trace, "crossings", "edge crossings inserted into both vertex lists",
             {{"count", double(n_cross)}});

  std::vector<int> s_node(n_cross), c_node(n_cross), s_first, c_first;
  std::vector<Node> sl = build_list(fs, cs, s_node, s_first);
  std::vector<Node> cl = build_list(fc, cc, c_node, c_first);
  for (int id = 0; id < n_cross; ++id) {
    sl[s_node[id]].twin = c_node[id];
    cl[c_node[id]].twin = s_node[id];
  }

  // Classify subject crossings: walking a contour from a vertex whose side is known, each
  // crossing flips between outside and inside the clip region.
  Contours result;
  for (std::size_t c = 0; c < s_first.size(); ++c) {
    bool inside = inside_contours(clip, sl[s_first[c]].p);
    bool any = false;
    int i = s_first[c];
    do {
      if (sl[i].crossing) {
        sl[i].entering = !inside;
        inside = !inside;
        any = true;
      }
      i = sl[i].next;
    } while (i != s_first[c]);
    // A contour that crosses nothing is wholly in or wholly out.
    if (!any && inside_contours(clip, sl[s_first[c]].p)) result.push_back(subject[c]);
  }
  for (std::size_t c = 0; c < c_first.size(); ++c) {
    bool any = false;
    int i = c_first[c];
    do {
      any = any || cl[i].crossing;
      i = cl[i].next;
    } while (i != c_first[c]);
    if (!any && inside_contours(subject, cl[c_first[c]].p)) result.push_back(clip[c]);
  }

  // The walk: start at an unvisited entering crossing, follow the subject to the next crossing,
  // switch to the clip polygon, follow it to the next crossing, switch back, until closed.
  const int limit = static_cast<int>(sl.size() + cl.size()) + 1;
  for (int start = 0; start < static_cast<int>(sl.size()); ++start) {
    if (!sl[start].crossing || !sl[start].entering || sl[start].visited) continue;
    Polygon out;
    bool on_subject = true;
    int cur = start;
    for (int steps = 0; steps <= limit; ++steps) {
      std::vector<Node>& list = on_subject ? sl : cl;
      std::vector<Node>& other = on_subject ? cl : sl;
      list[cur].visited = true;
      other[list[cur].twin].visited = true;
      out.push_back(list[cur].p);
      int i = list[cur].next;
      while (!list[i].crossing) {
        out.push_back(list[i].p);
        i = list[i].next;
      }
      // Switch polygons at the crossing reached.
      cur = list[i].twin;
      on_subject = !on_subject;
      if ((on_subject && cur == start) || (!on_subject && other[cur].twin == start)) break;
      if (on_subject ? sl[cur].visited : cl[cur].visited) break;  // guards malformed input
    }
    if (out.size() >= 3) result.push_back(std::move(out));
  }
  trace_step(trace, "result", "contours of the intersection",
             {{"contours", double(result.size())}});
  for (std::size_t i = 0; trace && i < result.size(); ++i) {
    std::string verts;
    for (glm::dvec2 v : result[i])
      verts += str_cat("(", format_number(v.x), ", ", format_number(v.y), ") ");
    trace_step(trace, str_cat("contour ", i + 1).c_str(), verts,
               {{"area", signed_area(result[i]) / 2}});
  }
  return result;
}

}  // namespace facet::clip
