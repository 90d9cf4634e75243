// Bezier patches (bezier_patch.hpp).
#include "facet/geom/bezier_patch.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"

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
  // A scale for "vanishing": the control net's extent.
  double extent = 0;
  for (const glm::dvec3& q : p.points) extent = std::max(extent, glm::length(q - p.points[0]));
  const double tiny = 1e-10 * extent * extent;
  // Towards the patch's centre, in ever smaller steps: the limit of the normal at a degenerate
  // edge or corner, approached from inside.
  for (double step : {0.0, 1e-7, 1e-5, 1e-3}) {
    const double uu = u + (0.5 - u) * step, vv = v + (0.5 - v) * step;
    const glm::dvec3 n = glm::cross(patch_du(p, uu, vv), patch_dv(p, uu, vv));
    if (glm::length(n) > tiny) return glm::normalize(n);
  }
  return glm::dvec3(0);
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
  const int side = divisions + 1;
  for (const BezierPatch& p : patches) {
    p.validate();
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (int i = 0; i < side; ++i) {
      const double u = static_cast<double>(i) / divisions;
      for (int j = 0; j < side; ++j) {
        const double v = static_cast<double>(j) / divisions;
        m.positions.push_back(glm::vec3(patch_point(p, u, v)));
        m.normals.push_back(glm::vec3(patch_normal(p, u, v)));
        m.texcoords.push_back({static_cast<float>(u), static_cast<float>(v)});
      }
    }
    for (int i = 0; i < divisions; ++i) {
      for (int j = 0; j < divisions; ++j) {
        const auto at = [&](int a, int b) {
          return base + static_cast<std::uint32_t>(a * side + b);
        };
        // Counter-clockwise about ∂p/∂u × ∂p/∂v (u along i, v along j).
        for (std::uint32_t k :
             {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
          m.indices.push_back(k);
      }
    }
  }
  return m;
}

}  // namespace facet::geom
