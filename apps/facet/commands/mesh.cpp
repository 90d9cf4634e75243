// `facet mesh SOURCE [-o OUT.obj|OUT.ply]`: a built-in shape or a mesh file, optionally
// subdivided, written as OBJ or PLY, with its counts: vertices, edges, faces and the Euler
// characteristic V − E + F of the polygons (2 for a closed surface of genus 0, 0 for a torus).
#include <memory>
#include <string>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/geom/mesh_file.hpp"
#include "facet/geom/ply_file.hpp"
#include "facet/geom/polygon_mesh.hpp"
#include "facet/geom/teapot.hpp"
#include "facet/scene/mesh_sources.hpp"

namespace facet::cli {

void add_mesh_command(CLI::App& app, Context& context) {
  struct Options {
    std::string source, output, subdivide;
    int levels = 1, tessellation = 12;
    double tolerance = 0;
    bool ascii = false, json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "mesh", "Make, subdivide and convert meshes (OBJ, PLY) and print their counts");
  std::string names;
  for (std::string_view n : scene::mesh_names())
    names += (names.empty() ? "" : ", ") + std::string(n);
  cmd->add_option("source", o->source, "a built-in shape (" + names + ") or an .obj or .ply file")
      ->required();
  cmd->add_option("-o,--output", o->output, "write the mesh (.obj or .ply)");
  cmd->add_option("--subdivide", o->subdivide, "loop or catmull-clark");
  cmd->add_option("--levels", o->levels, "subdivision levels, 1 to 6 (default 1)");
  cmd->add_option("--tessellation", o->tessellation,
                  "the teapot's divisions per patch side (default 12)");
  cmd->add_option("--tolerance", o->tolerance,
                  "the teapot tessellated adaptively within this distance, in (0, 1]");
  cmd->add_flag("--ascii", o->ascii, "write PLY as text instead of binary");
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer(
      "Examples: facet mesh cube --subdivide catmull-clark --levels 3 -o blob.obj\n"
      "          facet mesh teapot --tessellation 8 -o teapot.ply\n"
      "          facet mesh teapot --tolerance 0.005 -o teapot.obj");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      if (o->tessellation < 1 || o->tessellation > 64)
        throw_invalid_argument("--tessellation", o->tessellation, "must be in [1, 64]");
      if (!o->output.empty() && !geom::is_mesh_path(o->output))
        throw_invalid_argument("--output", o->output, "must end in .obj or .ply");
      std::optional<geom::Mesh> mesh;
      if (o->tolerance != 0) {
        if (o->source != "teapot")
          throw_invalid_argument("--tolerance", o->tolerance, "applies to the teapot only");
        mesh = geom::teapot_mesh_adaptive(o->tolerance);
      } else {
        mesh = scene::named_mesh(o->source, o->tessellation);
      }
      if (!mesh) {
        if (!geom::is_mesh_path(o->source))
          throw_invalid_argument("source", o->source,
                                 "is neither a built-in shape nor an .obj or .ply file");
        mesh = geom::read_mesh(o->source);
      }
      geom::PolygonMesh polygons = scene::subdivision_polygons(o->source, *mesh);
      if (!o->subdivide.empty()) {
        const auto scheme = scene::parse_subdivision_scheme(o->subdivide);
        if (!scheme)
          throw_invalid_argument("--subdivide", o->subdivide, "must be loop or catmull-clark");
        if (o->levels < 1 || o->levels > 6)
          throw_invalid_argument("--levels", o->levels, "must be in [1, 6]");
        polygons = scene::subdivide(polygons, *scheme, o->levels);
        mesh = scene::smooth_mesh(polygons);
      }
      if (!o->output.empty()) {
        geom::write_mesh(o->output, *mesh,
                         o->ascii ? geom::PlyFormat::kAscii : geom::PlyFormat::kBinaryLittleEndian);
      }
      const geom::EdgeList edges = geom::edge_list(polygons);
      const long long v = static_cast<long long>(polygons.positions.size()),
                      e = static_cast<long long>(edges.edges.size()),
                      f = static_cast<long long>(polygons.faces.size());
      if (o->json) {
        nlohmann::json j = {{"source", o->source},
                            {"vertices", v},
                            {"edges", e},
                            {"faces", f},
                            {"euler_characteristic", v - e + f},
                            {"mesh_vertices", mesh->positions.size()},
                            {"triangles", mesh->triangle_count()}};
        if (!o->output.empty()) j["output"] = o->output;
        print_json(context.out, j);
        return;
      }
      context.out << o->source << ": " << v << " vertices, " << e << " edges, " << f
                  << " faces (V - E + F = " << v - e + f << "); drawn as " << mesh->triangle_count()
                  << " triangles over " << mesh->positions.size() << " vertices\n";
      if (!o->output.empty()) context.out << o->output << "\n";
    };
  });
}

}  // namespace facet::cli
