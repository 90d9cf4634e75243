// Built-in meshes: the colour cube of the course texts (a unit cube about the origin whose
// vertex colours are their positions in the RGB cube), and a latitude–longitude sphere.
#pragma once

#include "facet/geom/mesh.hpp"
#include "facet/geom/polygon_mesh.hpp"

namespace facet::geom {

// Corners (±½, ±½, ±½), 12 triangles, counter-clockwise seen from outside; corner (x, y, z) has
// colour (x + ½, y + ½, z + ½). Faces are split as the texts' quad(a, b, c, d): (a, b, c),
// (a, c, d).
Mesh color_cube();
// The same cube as six quads (for Catmull–Clark), without colours.
PolygonMesh cube_polygons();

// The unit sphere about the origin with `slices` ≥ 3 around the z axis and `stacks` ≥ 2 from
// pole to pole, normals n = p (the sphere's own), counter-clockwise seen from outside. Each pole
// is one vertex. Throws kInvalidArgument for fewer slices or stacks.
Mesh uv_sphere(int slices, int stacks);

}  // namespace facet::geom
