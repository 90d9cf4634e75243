// Builds the command-line app from the subcommands, parses, runs the chosen action, and turns
// every failure into one line on stderr and an exit status.
#include "cli.hpp"

#include <algorithm>
#include <new>

#include "commands/command.hpp"
#include "facet/core/error.hpp"
#include "version.hpp"

namespace facet::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Context context{out, err, {}};
  CLI::App app("Facet: a software raster graphics system.", "facet");
  app.set_version_flag("--version", std::string("facet ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough(false);
  add_bench_command(app, context);
  add_composite_command(app, context);
  add_convert_command(app, context);
  add_demo_command(app, context);
  add_draw_command(app, context);
  add_info_command(app, context);
  add_mesh_command(app, context);
  add_render_command(app, context);
  add_trace_command(app, context);
  add_view_command(app, context);

  try {
    if (args.empty()) {
      out << app.help();
      return kExitUsage;
    }
    // CLI11 reports an unknown command only as "a subcommand is required"; name it instead.
    const auto known = app.get_subcommands([&](CLI::App* sub) { return sub->check_name(args[0]); });
    if (!args[0].starts_with('-') && known.empty()) {
      err << "facet: unknown command '" << args[0] << "' (try 'facet --help')\n";
      return kExitUsage;
    }
    // CLI11 wants the arguments last-first when given as a vector.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e, out, err);  // --help, --version
    err << "facet: " << e.what() << " (try 'facet --help')\n";
    return kExitUsage;
  }

  try {
    if (context.action) context.action();
    return kExitOk;
  } catch (const Error& e) {
    err << "facet: " << e.what() << "\n";
    return e.kind() == ErrorKind::kInvalidArgument ? kExitUsage : kExitInput;
  } catch (const std::bad_alloc&) {
    err << "facet: out of memory\n";
    return kExitInput;
  } catch (const std::exception& e) {
    err << "facet: internal error: " << e.what() << "\n";
    return kExitInput;
  }
}

}  // namespace facet::cli
