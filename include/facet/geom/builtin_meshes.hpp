// Built-in meshes: the colour cube of the course texts (a unit cube about the origin whose
// vertex colours are their positions in the RGB cube).
#pragma once

#include "facet/geom/mesh.hpp"

namespace facet::geom {

// Corners (±½, ±½, ±½), 12 triangles, counter-clockwise seen from outside; corner (x, y, z) has
// colour (x + ½, y + ½, z + ½). Faces are split as the texts' quad(a, b, c, d): (a, b, c),
// (a, c, d).
Mesh color_cube();

}  // namespace facet::geom
