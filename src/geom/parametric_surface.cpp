// Normals and grids of parametric surfaces (parametric_surface.hpp).
#include "facet/geom/parametric_surface.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

namespace facet::geom {

double net_extent(std::span<const glm::dvec3> points) noexcept {
  double e = 0;
  for (const glm::dvec3& q : points) e = std::max(e, glm::length(q - points[0]));
  return e;
}

glm::dvec3 surface_normal(const SurfacePartials& partials, double u, double v,
                          const SurfaceDomain& d, double extent) {
  const double tiny = 1e-10 * extent * extent;
  const double cu = 0.5 * (d.u0 + d.u1), cv = 0.5 * (d.v0 + d.v1);
  for (double step : {0.0, 1e-7, 1e-5, 1e-3}) {
    const auto [du, dv] = partials(u + (cu - u) * step, v + (cv - v) * step);
    const glm::dvec3 n = glm::cross(du, dv);
    if (glm::length(n) > tiny) return glm::normalize(n);
  }
  return glm::dvec3(0);
}

void append_surface_grid(Mesh& m, const std::function<glm::dvec3(double, double)>& point,
                         const SurfacePartials& partials, const SurfaceDomain& d, double extent,
                         int nu, int nv) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (int i = 0; i <= nu; ++i) {
    const double s = static_cast<double>(i) / nu, u = i == nu ? d.u1 : d.u0 + s * (d.u1 - d.u0);
    for (int j = 0; j <= nv; ++j) {
      const double t = static_cast<double>(j) / nv, v = j == nv ? d.v1 : d.v0 + t * (d.v1 - d.v0);
      m.positions.emplace_back(point(u, v));
      m.normals.emplace_back(surface_normal(partials, u, v, d, extent));
      m.texcoords.emplace_back(s, t);
    }
  }
  const auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(i * (nv + 1) + j); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                         at(i + 1, j + 1), at(i, j + 1)});
    }
  }
}

}  // namespace facet::geom
