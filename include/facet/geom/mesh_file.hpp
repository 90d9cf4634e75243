// Mesh files by extension: .obj (Wavefront) or .ply (Stanford), either case.
#pragma once

#include <string>

#include "facet/geom/mesh.hpp"
#include "facet/geom/ply_file.hpp"
#include "facet/geom/polygon_mesh.hpp"

namespace facet::geom {

// True for a path ending in .obj or .ply.
bool is_mesh_path(const std::string& path);

// Throw kInvalidArgument for another extension, and as read_obj/read_ply or write_obj/write_ply
// do. PLY is written in `ply_format`.
Mesh read_mesh(const std::string& path);
PolygonMesh read_polygon_mesh(const std::string& path);
void write_mesh(const std::string& path, const Mesh& mesh,
                PlyFormat ply_format = PlyFormat::kBinaryLittleEndian);
void write_mesh(const std::string& path, const PolygonMesh& mesh,
                PlyFormat ply_format = PlyFormat::kBinaryLittleEndian);

}  // namespace facet::geom
