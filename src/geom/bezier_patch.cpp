// Bezier patches (bezier_patch.hpp).
#include "facet/geom/bezier_patch.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/parametric_surface.hpp"

namespace facet::geom {
namespace {

// Row i of the control net (along v), or column j (along u).
std::vector<glm::dvec3> row(const BezierPatch& p, int i) {
  std::vector<glm::dvec3> r;
  for (int j = 0; j <= p.degree_v; ++j) r.push_back(p.at(i, j));
  return r;
}
std::vector<glm::dvec3> column(const BezierPatch& p, int j) {
  std::vector<glm::dvec3> c;
  for (int i = 0; i <= p.degree_u; ++i) c.push_back(p.at(i, j));
  return c;
}

// The curve in u through the rows evaluated at v (its control points), and the same for the
// v-derivative of each row.
std::vector<glm::dvec3> rows_at(const BezierPatch& p, double v, bool derivative) {
  std::vector<glm::dvec3> q;
  for (int i = 0; i <= p.degree_u; ++i) {
    const std::vector<glm::dvec3> r = row(p, i);
    q.push_back(derivative ? bezier_tangent(r, v) : de_casteljau_point(r, v));
  }
  return q;
}

double extent(const BezierPatch& p) {
  return net_extent(p.points);
}

SurfacePartials partials(const BezierPatch& p) {
  return [&p](double u, double v) { return std::pair{patch_du(p, u, v), patch_dv(p, u, v)}; };
}

}  // namespace

void BezierPatch::validate() const {
  if (degree_u < 1 || degree_u > 16 || degree_v < 1 || degree_v > 16)
    throw Error(ErrorKind::kInvalidArgument, "bezier patch: degrees must be in [1, 16]");
  const auto want = static_cast<std::size_t>((degree_u + 1) * (degree_v + 1));
  if (points.size() != want) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("bezier patch: degree ", degree_u, "×", degree_v, " needs ", want,
                        " control points, not ", points.size()));
  }
}

glm::dvec3 patch_point(const BezierPatch& p, double u, double v) {
  p.validate();
  return de_casteljau_point(rows_at(p, v, false), u);
}

glm::dvec3 patch_du(const BezierPatch& p, double u, double v) {
  p.validate();
  return bezier_tangent(rows_at(p, v, false), u);
}

glm::dvec3 patch_dv(const BezierPatch& p, double u, double v) {
  p.validate();
  return de_casteljau_point(rows_at(p, v, true), u);
}

glm::dvec3 patch_twist(const BezierPatch& p, double u, double v) {
  p.validate();
  return bezier_tangent(rows_at(p, v, true), u);
}

glm::dvec3 patch_normal(const BezierPatch& p, double u, double v) {
  return surface_normal(partials(p), u, v, SurfaceDomain{}, extent(p));
}

std::pair<BezierPatch, BezierPatch> split_patch_u(const BezierPatch& p, double u) {
  p.validate();
  BezierPatch a = p, b = p;
  for (int j = 0; j <= p.degree_v; ++j) {
    const BezierSplit s = split_bezier(column(p, j), u);
    for (int i = 0; i <= p.degree_u; ++i) {
      const auto k = static_cast<std::size_t>(i * (p.degree_v + 1) + j);
      a.points[k] = s.left[static_cast<std::size_t>(i)];
      b.points[k] = s.right[static_cast<std::size_t>(i)];
    }
  }
  return {a, b};
}

std::pair<BezierPatch, BezierPatch> split_patch_v(const BezierPatch& p, double v) {
  p.validate();
  BezierPatch a = p, b = p;
  for (int i = 0; i <= p.degree_u; ++i) {
    const BezierSplit s = split_bezier(row(p, i), v);
    for (int j = 0; j <= p.degree_v; ++j) {
      const auto k = static_cast<std::size_t>(i * (p.degree_v + 1) + j);
      a.points[k] = s.left[static_cast<std::size_t>(j)];
      b.points[k] = s.right[static_cast<std::size_t>(j)];
    }
  }
  return {a, b};
}

Mesh tessellate(std::span<const BezierPatch> patches, int divisions) {
  if (divisions < 1 || divisions > 256)
    throw_invalid_argument("divisions", divisions, "must be in [1, 256]");
  Mesh m;
  for (const BezierPatch& p : patches) {
    p.validate();
    append_surface_grid(
        m, [&](double u, double v) { return patch_point(p, u, v); }, partials(p), SurfaceDomain{},
        extent(p), divisions, divisions);
  }
  return m;
}

}  // namespace facet::geom
