// Where a scene's meshes come from, shared by the scene file and `facet mesh`: the built-in
// shapes by name, files, and subdivision surfaces made from either.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "facet/geom/mesh.hpp"
#include "facet/geom/polygon_mesh.hpp"

namespace facet::scene {

// cube, gasket, sphere, teapot, torus, cylinder, cone, disk, geosphere (docs/scene-format.md).
std::span<const std::string_view> mesh_names();
// The built-in mesh of that name, the teapot with `teapot_divisions` per patch side; nullopt for
// another name.
std::optional<geom::Mesh> named_mesh(std::string_view name, int teapot_divisions = 12);

enum class SubdivisionScheme { kLoop, kCatmullClark };
std::optional<SubdivisionScheme> parse_subdivision_scheme(std::string_view name);

// The polygons to subdivide for `source` (a name or a mesh file path) whose mesh is `mesh`: a
// file's own faces, the cube's six quads, otherwise the mesh's triangles joined where positions
// are equal.
geom::PolygonMesh subdivision_polygons(const std::string& source, const geom::Mesh& mesh);

// How many triangles `levels` of the scheme make of the polygons, and the most `subdivide`
// makes.
double subdivided_triangle_count(const geom::PolygonMesh& polygons, SubdivisionScheme scheme,
                                 int levels);
constexpr double kMaxSubdividedTriangles = 8e6;

// `levels` of the scheme (Loop fans polygons into triangles first). Throws kInvalidArgument when
// the result would pass kMaxSubdividedTriangles, or as the subdivision does (a non-manifold mesh,
// levels outside [0, 8]).
geom::PolygonMesh subdivide(const geom::PolygonMesh& polygons, SubdivisionScheme scheme,
                            int levels);

// The polygons triangulated, with smooth vertex normals: how a subdivision surface is drawn.
geom::Mesh smooth_mesh(const geom::PolygonMesh& polygons);

}  // namespace facet::scene
