// `facet trace view`: the camera basis u, v, n and the view matrix, from eye/at/up (LookAt) or
// from the PHIGS view reference point, view-plane normal and view-up vector.
#include <memory>
#include <string>

#include "commands/command.hpp"
#include "commands/matrix_text.hpp"
#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/xform/camera.hpp"
#include "facet/xform/transform3d.hpp"

namespace facet::cli {

void add_trace_view(CLI::App& parent, Context& context) {
  struct Options {
    std::string eye, at, up = "0,1,0", vrp, vpn, vup;
    std::string points;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = parent.add_subcommand(
      "view", "Build a viewing transformation, showing the camera axes u, v, n");
  cmd->add_option("--eye", options->eye, "camera position X,Y,Z (LookAt form)");
  cmd->add_option("--at", options->at, "point looked at X,Y,Z (LookAt form)");
  cmd->add_option("--up", options->up, "up direction X,Y,Z (default 0,1,0)");
  cmd->add_option("--vrp", options->vrp, "view reference point X,Y,Z (PHIGS form)");
  cmd->add_option("--vpn", options->vpn, "view-plane normal X,Y,Z (PHIGS form)");
  cmd->add_option("--vup", options->vup, "view-up vector X,Y,Z (PHIGS form)");
  cmd->add_option("--points", options->points, "world points to show in eye coordinates");
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->footer(
      "Example: facet trace view --eye 0,0,5 --at 0,0,0 --up 0,1,0\n"
      "         facet trace view --vrp 1,2,3 --vpn 0,0,1 --vup 0,1,0");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      const bool lookat = !options->eye.empty() || !options->at.empty();
      const bool phigs = !options->vrp.empty() || !options->vpn.empty() || !options->vup.empty();
      if (lookat == phigs) {
        throw Error(ErrorKind::kInvalidArgument,
                    "give either --eye and --at (with --up) or --vrp, --vpn and --vup");
      }
      Trace trace;
      glm::dmat4 view;
      if (lookat) {
        if (options->eye.empty() || options->at.empty()) {
          throw Error(ErrorKind::kInvalidArgument, "the LookAt form needs both --eye and --at");
        }
        view = xform::look_at(parse_vec3(options->eye, "--eye"), parse_vec3(options->at, "--at"),
                              parse_vec3(options->up, "--up"), &trace);
      } else {
        if (options->vrp.empty() || options->vpn.empty() || options->vup.empty()) {
          throw Error(ErrorKind::kInvalidArgument, "the PHIGS form needs --vrp, --vpn and --vup");
        }
        view =
            xform::view_matrix(parse_vec3(options->vrp, "--vrp"), parse_vec3(options->vpn, "--vpn"),
                               parse_vec3(options->vup, "--vup"), &trace);
      }
      std::vector<std::vector<double>> world, eye;
      if (!options->points.empty()) world = parse_points(options->points, 3, "--points");
      for (const auto& p : world) {
        const glm::dvec3 e = xform::transform_point(view, {p[0], p[1], p[2]});
        eye.push_back({clean(e.x), clean(e.y), clean(e.z)});
      }
      auto axis = [&](const char* label) {
        for (const TraceStep& s : trace.steps()) {
          if (s.label == label)
            return std::vector<double>{clean(s.values[0].value), clean(s.values[1].value),
                                       clean(s.values[2].value)};
        }
        return std::vector<double>{};
      };
      if (options->json) {
        const nlohmann::json steps = steps_to_json(trace);
        print_json(context.out, {{"u", axis("u")},
                                 {"v", axis("v")},
                                 {"n", axis("n")},
                                 {"matrix", matrix_rows(view)},
                                 {"steps", steps},
                                 {"points", eye}});
        return;
      }
      print_steps(context.out, trace, "");
      context.out << "view matrix M = R T(-VRP):\n" << format_rows(matrix_rows(view), "  ");
      for (std::size_t i = 0; i < world.size(); ++i) {
        context.out << "  world " << format_tuple(world[i]) << " -> eye " << format_tuple(eye[i])
                    << "\n";
      }
    };
  });
}

}  // namespace facet::cli
