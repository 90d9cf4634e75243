// Adaptive, crack-free tessellation of Bezier patches (adaptive_tessellation.hpp).
#include "facet/geom/adaptive_tessellation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"

namespace facet::geom {
namespace {

constexpr int kMaxSteps = 256;

double worst_second_difference(std::span<const glm::dvec3> p) {
  double worst = 0;
  for (std::size_t k = 0; k + 2 < p.size(); ++k)
    worst = std::max(worst, glm::length(p[k] - 2.0 * p[k + 1] + p[k + 2]));
  return worst;
}

int steps_for(double d2, int degree, double tolerance) {
  const double bound = degree * (degree - 1) * d2 / (8 * tolerance);
  return std::clamp(static_cast<int>(std::ceil(std::sqrt(bound))), 1, kMaxSteps);
}

bool lexicographically_less(const glm::dvec3& a, const glm::dvec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// A boundary curve of a patch, in the patch's direction, with what its vertices need: the
// control points in the canonical direction (the lexicographically smaller of the two orders)
// and whether that is reversed.
struct Edge {
  std::vector<glm::dvec3> canonical;
  bool reversed = false;
  int steps = 1;

  explicit Edge(std::vector<glm::dvec3> points) {
    std::vector<glm::dvec3> back(points.rbegin(), points.rend());
    reversed = std::lexicographical_compare(back.begin(), back.end(), points.begin(), points.end(),
                                            lexicographically_less);
    canonical = reversed ? std::move(back) : std::move(points);
  }
  // Vertex k of `steps` in the patch's direction, from the canonical curve at a canonical
  // parameter: the same bits whichever patch asks.
  glm::dvec3 vertex(int k) const {
    const int c = reversed ? steps - k : k;
    return de_casteljau_point(canonical, static_cast<double>(c) / steps);
  }
};

struct EdgeKeyLess {
  bool operator()(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                        lexicographically_less);
  }
};

// The four boundary curves: v = 0 and v = 1 run along u (columns of the net), u = 1 and u = 0
// along v (rows), in the order bottom, right, top, left.
std::array<Edge, 4> edges_of(const BezierPatch& p) {
  const int m = p.degree_u, n = p.degree_v;
  std::vector<glm::dvec3> v0, v1, u0, u1;
  for (int i = 0; i <= m; ++i) {
    v0.push_back(p.at(i, 0));
    v1.push_back(p.at(i, n));
  }
  for (int j = 0; j <= n; ++j) {
    u0.push_back(p.at(0, j));
    u1.push_back(p.at(m, j));
  }
  return {Edge(v0), Edge(u1), Edge(v1), Edge(u0)};
}

// Counts nu, nv for which the patch's grid triangles stay within the tolerance. On a grid cell
// of hu × hv cut into two triangles, linear interpolation errs by at most
// (|S_uu|·hu² + |S_vv|·hv²)/8 + |S_uv|·hu·hv/4, with |S_uu| ≤ m(m − 1)·max|Δ²_u P|,
// |S_vv| ≤ n(n − 1)·max|Δ²_v P| and |S_uv| ≤ m·n·max|Δ_uv P| from the control net.
std::pair<int, int> interior_counts(const BezierPatch& p, double tolerance) {
  const int m = p.degree_u, n = p.degree_v;
  double du2 = 0, dv2 = 0, twist = 0;
  for (int j = 0; j <= n; ++j) {
    std::vector<glm::dvec3> c;
    for (int i = 0; i <= m; ++i) c.push_back(p.at(i, j));
    du2 = std::max(du2, worst_second_difference(c));
  }
  for (int i = 0; i <= m; ++i) {
    std::vector<glm::dvec3> r;
    for (int j = 0; j <= n; ++j) r.push_back(p.at(i, j));
    dv2 = std::max(dv2, worst_second_difference(r));
  }
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      twist = std::max(
          twist, glm::length(p.at(i + 1, j + 1) - p.at(i + 1, j) - p.at(i, j + 1) + p.at(i, j)));
  const double suu = m * (m - 1) * du2, svv = n * (n - 1) * dv2, suv = m * n * twist;
  const auto bound = [&](double nu, double nv) {
    return (suu / (nu * nu) + svv / (nv * nv)) / 8 + suv / (4 * nu * nv);
  };
  // Half the tolerance to each direction, then both grown together until the whole bound holds.
  double nu = std::max(1.0, std::ceil(std::sqrt(suu / (4 * tolerance))));
  double nv = std::max(1.0, std::ceil(std::sqrt(svv / (4 * tolerance))));
  while (bound(nu, nv) > tolerance && (nu < kMaxSteps || nv < kMaxSteps)) {
    nu = std::min<double>(kMaxSteps, nu + std::max(1.0, std::floor(nu / 8)));
    nv = std::min<double>(kMaxSteps, nv + std::max(1.0, std::floor(nv / 8)));
  }
  return {static_cast<int>(nu), static_cast<int>(nv)};
}

class PatchTessellator {
 public:
  // The interior counts and the four edges with their (shared) step counts.
  PatchTessellator(const BezierPatch& p, std::pair<int, int> counts, std::array<Edge, 4> edges,
                   Mesh& out)
      : p_(p), out_(out), edges_(std::move(edges)), nu_(counts.first), nv_(counts.second) {}

  void run() {
    const bool regular = edges_[0].steps == nu_ && edges_[2].steps == nu_ &&
                         edges_[1].steps == nv_ && edges_[3].steps == nv_;
    if (regular) return grid();
    nu_ = std::max(nu_, 2);
    nv_ = std::max(nv_, 2);
    ring();
  }

 private:
  std::uint32_t add(glm::dvec3 position, double u, double v) {
    out_.positions.emplace_back(position);
    out_.normals.emplace_back(patch_normal(p_, u, v));
    out_.texcoords.emplace_back(u, v);
    return static_cast<std::uint32_t>(out_.positions.size() - 1);
  }
  double u_at(int i) const { return static_cast<double>(i) / nu_; }
  double v_at(int j) const { return static_cast<double>(j) / nv_; }

  // Every edge count equal to the interior's: a plain grid whose boundary vertices come from the
  // edges.
  void grid() {
    std::vector<std::uint32_t> at(static_cast<std::size_t>((nu_ + 1) * (nv_ + 1)));
    const auto idx = [&](int i, int j) -> std::uint32_t& {
      return at[static_cast<std::size_t>(i * (nv_ + 1) + j)];
    };
    for (int i = 0; i <= nu_; ++i) {
      for (int j = 0; j <= nv_; ++j) {
        const double u = u_at(i), v = v_at(j);
        glm::dvec3 q;
        if (j == 0)
          q = edges_[0].vertex(i);
        else if (j == nv_)
          q = edges_[2].vertex(i);
        else if (i == 0)
          q = edges_[3].vertex(j);
        else if (i == nu_)
          q = edges_[1].vertex(j);
        else
          q = patch_point(p_, u, v);
        idx(i, j) = add(q, u, v);
      }
    }
    for (int i = 0; i < nu_; ++i)
      for (int j = 0; j < nv_; ++j)
        out_.indices.insert(out_.indices.end(), {idx(i, j), idx(i + 1, j), idx(i + 1, j + 1),
                                                 idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)});
  }

  struct Strand {
    std::vector<std::uint32_t> vertex;
    std::vector<double> param;  // along the side, increasing
  };

  // Triangles between the boundary and the inner row along one side, counter-clockwise with the
  // interior on the left of the boundary's direction.
  void stitch(const Strand& outer, const Strand& inner) {
    std::size_t a = 0, b = 0;
    while (a + 1 < outer.vertex.size() || b + 1 < inner.vertex.size()) {
      const bool advance_outer =
          b + 1 >= inner.vertex.size() ||
          (a + 1 < outer.vertex.size() &&
           outer.param[a] + outer.param[a + 1] <= inner.param[b] + inner.param[b + 1]);
      if (advance_outer) {
        out_.indices.insert(out_.indices.end(),
                            {outer.vertex[a], outer.vertex[a + 1], inner.vertex[b]});
        ++a;
      } else {
        out_.indices.insert(out_.indices.end(),
                            {outer.vertex[a], inner.vertex[b + 1], inner.vertex[b]});
        ++b;
      }
    }
  }

  // The interior grid (i in 1 … nu − 1, j in 1 … nv − 1) and a stitched strip on each side.
  void ring() {
    const int iu = nu_ - 1, iv = nv_ - 1;  // interior vertices per row and column
    std::vector<std::uint32_t> inner(static_cast<std::size_t>(iu * iv));
    const auto in = [&](int i, int j) -> std::uint32_t& {
      return inner[static_cast<std::size_t>((i - 1) * iv + (j - 1))];
    };
    for (int i = 1; i < nu_; ++i)
      for (int j = 1; j < nv_; ++j)
        in(i, j) = add(patch_point(p_, u_at(i), v_at(j)), u_at(i), v_at(j));
    for (int i = 1; i + 1 < nu_; ++i)
      for (int j = 1; j + 1 < nv_; ++j)
        out_.indices.insert(out_.indices.end(), {in(i, j), in(i + 1, j), in(i + 1, j + 1), in(i, j),
                                                 in(i + 1, j + 1), in(i, j + 1)});
    // The corners, shared by two sides each.
    const std::uint32_t c00 = add(p_.at(0, 0), 0, 0), c10 = add(p_.at(p_.degree_u, 0), 1, 0),
                        c11 = add(p_.at(p_.degree_u, p_.degree_v), 1, 1),
                        c01 = add(p_.at(0, p_.degree_v), 0, 1);
    // Boundary vertices of side s (excluding corners), at parameter t of the patch's direction.
    const auto side = [&](int s, std::uint32_t first, std::uint32_t last, bool backwards,
                          auto uv_of) {
      const Edge& e = edges_[static_cast<std::size_t>(s)];
      Strand outer;
      outer.vertex.push_back(first);
      outer.param.push_back(0);
      for (int k = 1; k < e.steps; ++k) {
        const int kk = backwards ? e.steps - k : k;  // the vertex's index in the patch direction
        const double t = static_cast<double>(kk) / e.steps;
        const glm::dvec2 uv = uv_of(t);
        outer.vertex.push_back(add(e.vertex(kk), uv.x, uv.y));
        outer.param.push_back(static_cast<double>(k) / e.steps);
      }
      outer.vertex.push_back(last);
      outer.param.push_back(1);
      return outer;
    };
    // Bottom (v = 0), left to right; its inner row is j = 1.
    Strand bottom_in, right_in, top_in, left_in;
    for (int i = 1; i < nu_; ++i) {
      bottom_in.vertex.push_back(in(i, 1));
      bottom_in.param.push_back(u_at(i));
      top_in.vertex.push_back(in(nu_ - i, iv));
      top_in.param.push_back(u_at(i));
    }
    for (int j = 1; j < nv_; ++j) {
      right_in.vertex.push_back(in(iu, j));
      right_in.param.push_back(v_at(j));
      left_in.vertex.push_back(in(1, nv_ - j));
      left_in.param.push_back(v_at(j));
    }
    stitch(side(0, c00, c10, false, [](double t) { return glm::dvec2(t, 0); }), bottom_in);
    stitch(side(1, c10, c11, false, [](double t) { return glm::dvec2(1, t); }), right_in);
    stitch(side(2, c11, c01, true, [](double t) { return glm::dvec2(t, 1); }), top_in);
    stitch(side(3, c01, c00, true, [](double t) { return glm::dvec2(0, t); }), left_in);
  }

  const BezierPatch& p_;
  Mesh& out_;
  std::array<Edge, 4> edges_;
  int nu_ = 1, nv_ = 1;
};

}  // namespace

int flatness_steps(std::span<const glm::dvec3> points, double tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw_invalid_argument("tolerance", tolerance, "must be positive");
  if (points.size() < 3) return 1;
  return steps_for(worst_second_difference(points), static_cast<int>(points.size()) - 1, tolerance);
}

Mesh tessellate_adaptive(std::span<const BezierPatch> patches, double tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw_invalid_argument("tolerance", tolerance, "must be positive");
  // Each boundary curve is cut as finely as the finest patch along it needs, so the patches on
  // either side cut it alike.
  std::vector<std::pair<int, int>> counts;
  std::vector<std::array<Edge, 4>> edges;
  std::map<std::vector<glm::dvec3>, int, EdgeKeyLess> steps;
  for (const BezierPatch& p : patches) {
    p.validate();
    counts.push_back(interior_counts(p, tolerance));
    edges.push_back(edges_of(p));
    for (std::size_t s = 0; s < 4; ++s) {
      const int need = s % 2 == 0 ? counts.back().first : counts.back().second;
      int& e = steps[edges.back()[s].canonical];
      e = std::max(e, need);
    }
  }
  Mesh m;
  for (std::size_t k = 0; k < patches.size(); ++k) {
    for (Edge& e : edges[k]) e.steps = steps[e.canonical];
    PatchTessellator(patches[k], counts[k], std::move(edges[k]), m).run();
  }
  return m;
}

}  // namespace facet::geom
