// Reading Wavefront OBJ meshes: v (with optional per-vertex colour), vt, vn and f (polygons of
// any size; v, v/t, v//n and v/t/n forms; negative indices count back from the end). Groups,
// materials and free-form statements are read past. Errors name the file, the line and what was
// wrong.
#pragma once

#include <string>
#include <string_view>

#include "facet/geom/mesh.hpp"
#include "facet/geom/polygon_mesh.hpp"

namespace facet::geom {

// As an indexed triangle mesh: faces fan-triangulated, one vertex per distinct (position,
// texture coordinate, normal) combination. Throws Error: kIo when the file cannot be read,
// kInput for malformed contents.
Mesh read_obj(const std::string& path);
Mesh parse_obj(std::string_view text, const std::string& name);

// As polygons over the file's own positions (for subdivision); normals and texture coordinates
// are left out. A face using a vertex twice is an input error.
PolygonMesh read_obj_polygons(const std::string& path);
PolygonMesh parse_obj_polygons(std::string_view text, const std::string& name);

}  // namespace facet::geom
