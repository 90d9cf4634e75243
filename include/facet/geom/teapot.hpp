// The Utah teapot: Newell's 32 bicubic Bezier patches over 306 vertices (rim, body, handle,
// spout, lid and bottom), compiled in from data/teapot.bpt, and the reader of that format: a
// patch count, then 16 one-based vertex indices per patch, then a vertex count, then x, y, z per
// vertex, separated by commas and white space. The data has z up; the mesh is turned to y up for
// the camera conventions of the scenes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "facet/geom/bezier_patch.hpp"
#include "facet/geom/mesh.hpp"

namespace facet::geom {

// Throws kInput naming `name` and the line for malformed text (a count that disagrees, an index
// out of range, a non-finite coordinate).
std::vector<BezierPatch> read_bpt(std::string_view text, const std::string& name);

// Newell's patches as the data has them: z up, ∂p/∂u × ∂p/∂v pointing into the pot.
std::vector<BezierPatch> newell_patches();
// z up, as in the data; u and v swapped from Newell's order so that ∂p/∂u × ∂p/∂v points out.
std::vector<BezierPatch> teapot_patches();

// The teapot tessellated with `divisions` per patch side (1 to 64), turned to y up (x stays,
// the data's z becomes y, its y becomes −z), resting on y = 0.
Mesh teapot_mesh(int divisions = 10);
// The same, tessellated adaptively within `tolerance` (in the teapot's units; it is 3.15 tall),
// in (0, 1].
Mesh teapot_mesh_adaptive(double tolerance);

}  // namespace facet::geom
