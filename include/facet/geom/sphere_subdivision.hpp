// A sphere by recursive subdivision, as the texts build it: start from a regular polyhedron
// inscribed in the unit sphere (the tetrahedron of the texts, (0, 0, 1), (0, 2√2/3, −⅓),
// (−√6/3, −√2/3, −⅓), (√6/3, −√2/3, −⅓), or the octahedron ±x, ±y, ±z), then split every
// triangle into four at its edge midpoints and push the new vertices out to the sphere
// (normalize), `depth` times. Vertices are shared (one per edge midpoint), normals are the
// positions, triangles are counter-clockwise seen from outside: F = F0·4^depth triangles.
#pragma once

#include "facet/geom/mesh.hpp"

namespace facet::geom {

enum class BasePolyhedron { kTetrahedron, kOctahedron };

// depth in [0, 10]; throws kInvalidArgument otherwise.
Mesh subdivided_sphere(BasePolyhedron base, int depth);

}  // namespace facet::geom
