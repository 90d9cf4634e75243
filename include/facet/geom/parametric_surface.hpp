// What every parametric surface p(u, v) shares: the unit normal ∂p/∂u × ∂p/∂v, taken as its
// limit from inside the domain where it vanishes (a degenerate edge or corner, where a row of the
// control net collapses to a point), and tessellation over a grid of the domain.
#pragma once

#include <functional>
#include <span>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "facet/geom/mesh.hpp"

namespace facet::geom {

struct SurfaceDomain {
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
};

// A control net's size: the farthest point from the first (the scale below which a normal counts
// as vanishing).
double net_extent(std::span<const glm::dvec3> points) noexcept;

// ∂p/∂u and ∂p/∂v at (u, v).
using SurfacePartials = std::function<std::pair<glm::dvec3, glm::dvec3>(double u, double v)>;

// The unit normal; where ∂p/∂u × ∂p/∂v is below (1e-10·extent)², the normal a little way towards
// the domain's centre, in steps of 1e-7, 1e-5 and 1e-3 of the way; (0, 0, 0) if it vanishes
// there too. `extent` is the surface's size (the control net's).
glm::dvec3 surface_normal(const SurfacePartials& partials, double u, double v,
                          const SurfaceDomain& domain, double extent);

// Appends a (nu + 1) × (nv + 1) grid of vertices over the domain — positions from `point`,
// normals by surface_normal, texture coordinates the parameters mapped to [0, 1] — and 2·nu·nv
// triangles counter-clockwise about the normal (u along i, v along j).
void append_surface_grid(Mesh& mesh, const std::function<glm::dvec3(double u, double v)>& point,
                         const SurfacePartials& partials, const SurfaceDomain& domain,
                         double extent, int nu, int nv);

}  // namespace facet::geom
