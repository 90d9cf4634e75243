// The 3D Sierpinski gasket of the course texts: each face of a tetrahedron divided recursively
// into four triangles, of which the three at the corners are kept. Faces are coloured red,
// green, blue and black, as in the texts' program.
#pragma once

#include "facet/geom/mesh.hpp"

namespace facet::proc {

// `levels` subdivisions (0 to 8): 4 · 3^levels triangles. Throws kInvalidArgument otherwise.
geom::Mesh sierpinski_gasket(int levels);

}  // namespace facet::proc
