// Writing Wavefront OBJ: v (with r g b when the mesh has colours), vt, vn and one f per
// triangle or polygon, 1-based, each corner naming the same index in every list (a Mesh's
// attributes are per vertex). Numbers are written so that they read back exactly.
#pragma once

#include <string>

#include "facet/geom/mesh.hpp"
#include "facet/geom/polygon_mesh.hpp"

namespace facet::geom {

std::string format_obj(const Mesh& mesh);
std::string format_obj(const PolygonMesh& mesh);
// Through a temporary file and a rename: an error (kIo) leaves no partial file.
void write_obj(const std::string& path, const Mesh& mesh);
void write_obj(const std::string& path, const PolygonMesh& mesh);

}  // namespace facet::geom
