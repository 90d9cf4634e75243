// Mesh files by extension (mesh_file.hpp).
#include "facet/geom/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "facet/core/error.hpp"
#include "facet/geom/obj_reader.hpp"
#include "facet/geom/obj_writer.hpp"
#include "facet/geom/ply_file.hpp"

namespace facet::geom {
namespace {

enum class MeshFormat { kObj, kPly, kOther };

MeshFormat format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return MeshFormat::kObj;
  if (ext == ".ply") return MeshFormat::kPly;
  return MeshFormat::kOther;
}

MeshFormat known_format(const std::string& path) {
  const MeshFormat f = format_of(path);
  if (f == MeshFormat::kOther)
    throw_invalid_argument("mesh file", path, "must end in .obj or .ply");
  return f;
}

}  // namespace

bool is_mesh_path(const std::string& path) {
  return format_of(path) != MeshFormat::kOther;
}

Mesh read_mesh(const std::string& path) {
  return known_format(path) == MeshFormat::kObj ? read_obj(path) : read_ply(path);
}

PolygonMesh read_polygon_mesh(const std::string& path) {
  return known_format(path) == MeshFormat::kObj ? read_obj_polygons(path) : read_ply_polygons(path);
}

void write_mesh(const std::string& path, const Mesh& mesh, PlyFormat ply_format) {
  if (known_format(path) == MeshFormat::kObj) return write_obj(path, mesh);
  write_ply(path, mesh, ply_format);
}

void write_mesh(const std::string& path, const PolygonMesh& mesh, PlyFormat ply_format) {
  if (known_format(path) == MeshFormat::kObj) return write_obj(path, mesh);
  write_ply(path, mesh, ply_format);
}

}  // namespace facet::geom
