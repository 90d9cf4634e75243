// The PLY (Stanford polygon) format, ASCII and binary, little- or big-endian. Reading takes the
// "vertex" element's x, y, z and, when present, nx, ny, nz, texture coordinates (s, t; u, v;
// texture_u, texture_v; or texture_s, texture_t) and colours (red, green, blue, alpha: integers
// over 0–255 or floats over 0–1), and the "face" element's vertex_indices (or vertex_index)
// lists; any other element or property is read past, whatever its type. Errors name the file and
// what was wrong (kInput), or the file that could not be read (kIo).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "facet/geom/mesh.hpp"
#include "facet/geom/polygon_mesh.hpp"

namespace facet::geom {

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

// Faces fanned into triangles; the vertices keep the file's order and attributes.
Mesh parse_ply(std::span<const std::uint8_t> bytes, const std::string& name);
Mesh read_ply(const std::string& path);
// Positions and polygons only.
PolygonMesh parse_ply_polygons(std::span<const std::uint8_t> bytes, const std::string& name);
PolygonMesh read_ply_polygons(const std::string& path);

// A Mesh as float x y z [nx ny nz] [s t] [uchar red green blue alpha] and triangles; a
// PolygonMesh as double x y z and its polygons. Writing goes through a temporary file and a
// rename.
std::vector<std::uint8_t> format_ply(const Mesh& mesh, PlyFormat format);
std::vector<std::uint8_t> format_ply(const PolygonMesh& mesh, PlyFormat format);
void write_ply(const std::string& path, const Mesh& mesh,
               PlyFormat format = PlyFormat::kBinaryLittleEndian);
void write_ply(const std::string& path, const PolygonMesh& mesh,
               PlyFormat format = PlyFormat::kBinaryLittleEndian);

}  // namespace facet::geom
