// Reading Wavefront OBJ meshes: v (with optional per-vertex colour), vn and f (polygons of any
// size, fan-triangulated; v, v/t, v//n and v/t/n forms; negative indices count back from the
// end). Groups, materials and texture coordinates are read past. Errors name the file, the line
// and what was wrong.
#pragma once

#include <string>
#include <string_view>

#include "facet/geom/mesh.hpp"

namespace facet::geom {

// Throws Error: kIo when the file cannot be read, kInput for malformed contents.
Mesh read_obj(const std::string& path);
Mesh parse_obj(std::string_view text, const std::string& name);

}  // namespace facet::geom
