// The surface's parametric derivatives at each vertex of a textured mesh: p_u = ∂p/∂s and
// p_v = ∂p/∂t, with (s, t) the texture coordinates — what bump mapping perturbs the normal
// along (Blinn) and what a tangent-space normal map is expressed in.
//
// On each triangle, [p_u p_v] = [e1 e2] · [Δ1 Δ2]⁻¹ for edges e1 = p1 − p0, e2 = p2 − p0 and
// their coordinate differences Δ1, Δ2; a vertex takes the mean of its triangles' (weighted by
// their area in the texture, so that tiny texture triangles count little).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "facet/geom/mesh.hpp"

namespace facet::geom {

struct SurfaceTangents {
  glm::vec3 pu{0}, pv{0};
};

// One per position. Throws kInvalidArgument (from Mesh::validate) for an invalid mesh, and for
// one without texture coordinates. Triangles whose coordinates are degenerate add nothing; a
// vertex with no other triangle gets zero tangents.
std::vector<SurfaceTangents> surface_tangents(const Mesh& mesh);

}  // namespace facet::geom
