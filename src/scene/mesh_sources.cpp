// Named meshes, files and subdivision (mesh_sources.hpp).
#include "facet/scene/mesh_sources.hpp"

#include <array>
#include <cmath>

#include "facet/core/error.hpp"
#include "facet/geom/builtin_meshes.hpp"
#include "facet/geom/mesh_file.hpp"
#include "facet/geom/normals.hpp"
#include "facet/geom/quadric_meshes.hpp"
#include "facet/geom/sphere_subdivision.hpp"
#include "facet/geom/subdivision_surfaces.hpp"
#include "facet/geom/teapot.hpp"
#include "facet/proc/sierpinski_gasket.hpp"

namespace facet::scene {

std::span<const std::string_view> mesh_names() {
  static constexpr std::array<std::string_view, 9> kNames = {
      "cube", "gasket", "sphere", "teapot", "torus", "cylinder", "cone", "disk", "geosphere"};
  return kNames;
}

std::optional<geom::Mesh> named_mesh(std::string_view name, int teapot_divisions) {
  if (name == "cube") return geom::color_cube();
  if (name == "gasket") return proc::sierpinski_gasket(4);
  if (name == "sphere") return geom::uv_sphere(48, 24);
  if (name == "teapot") return geom::teapot_mesh(teapot_divisions);
  if (name == "torus") return geom::torus(0.25, 0.75, 24, 48);
  if (name == "cylinder") return geom::quadric_cylinder(0.5, 0.5, 1, 48, 1);
  if (name == "cone") return geom::quadric_cylinder(0.5, 0, 1, 48, 4);
  if (name == "disk") return geom::quadric_disk(0, 0.5, 48, 1);
  if (name == "geosphere") return geom::subdivided_sphere(geom::BasePolyhedron::kOctahedron, 4);
  return std::nullopt;
}

std::optional<SubdivisionScheme> parse_subdivision_scheme(std::string_view name) {
  if (name == "loop") return SubdivisionScheme::kLoop;
  if (name == "catmull-clark") return SubdivisionScheme::kCatmullClark;
  return std::nullopt;
}

geom::PolygonMesh subdivision_polygons(const std::string& source, const geom::Mesh& mesh) {
  if (source == "cube") return geom::cube_polygons();
  if (geom::is_mesh_path(source)) return geom::read_polygon_mesh(source);
  return geom::polygon_mesh(mesh);
}

double subdivided_triangle_count(const geom::PolygonMesh& polygons, SubdivisionScheme scheme,
                                 int levels) {
  const bool loop = scheme == SubdivisionScheme::kLoop;
  double triangles = 0;
  if (levels == 0) {
    for (const auto& f : polygons.faces) triangles += static_cast<double>(f.size()) - 2;
    return triangles;
  }
  // Loop makes four triangles of each (an n-gon being n − 2); Catmull–Clark n quads of an n-gon,
  // then four of each quad.
  for (const auto& f : polygons.faces) {
    const auto n = static_cast<double>(f.size());
    triangles += loop ? n - 2 : 2 * n;
  }
  return triangles * std::pow(4.0, loop ? levels : levels - 1);
}

geom::PolygonMesh subdivide(const geom::PolygonMesh& polygons, SubdivisionScheme scheme,
                            int levels) {
  if (subdivided_triangle_count(polygons, scheme, levels) > kMaxSubdividedTriangles)
    throw_invalid_argument("subdivision levels", levels,
                           "would make more than 8 million triangles");
  if (scheme == SubdivisionScheme::kCatmullClark)
    return geom::catmull_clark_subdivide(polygons, levels);
  // Loop takes triangles: other polygons are fanned first.
  geom::PolygonMesh triangles{polygons.positions, {}};
  for (const std::vector<std::uint32_t>& f : polygons.faces) {
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      triangles.faces.push_back({f[0], f[k], f[k + 1]});
  }
  return geom::loop_subdivide(triangles, levels);
}

geom::Mesh smooth_mesh(const geom::PolygonMesh& polygons) {
  return geom::with_vertex_normals(geom::triangulate(polygons));
}

}  // namespace facet::scene
