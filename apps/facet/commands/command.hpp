// What every subcommand file provides: a function that adds the subcommand to the app. Parsing
// only records what to do in `Context::action`; cli.cpp runs it after parsing succeeded, so
// parse errors and run-time errors are reported separately.
#pragma once

#include <functional>
#include <ostream>

#include <CLI/CLI.hpp>

namespace facet::cli {

struct Context {
  std::ostream& out;
  std::ostream& err;
  std::function<void()> action;  // set by the chosen subcommand's callback
};

void add_bench_command(CLI::App& app, Context& context);
void add_composite_command(CLI::App& app, Context& context);
void add_convert_command(CLI::App& app, Context& context);
void add_demo_command(CLI::App& app, Context& context);
void add_draw_command(CLI::App& app, Context& context);
void add_info_command(CLI::App& app, Context& context);
void add_mesh_command(CLI::App& app, Context& context);
void add_render_command(CLI::App& app, Context& context);
void add_trace_command(CLI::App& app, Context& context);
void add_view_command(CLI::App& app, Context& context);

// Subcommands of `trace`, each in its own file.
void add_trace_transform(CLI::App& trace, Context& context);
void add_trace_project(CLI::App& trace, Context& context);
void add_trace_view(CLI::App& trace, Context& context);
void add_trace_clip(CLI::App& trace, Context& context);    // clip-line and clip-polygon
void add_trace_raster(CLI::App& trace, Context& context);  // line, circle, ellipse
void add_trace_curves(CLI::App& trace, Context& context);
void add_trace_hsr(CLI::App& trace, Context& context);  // depth-sort, warnock, bsp  // bezier,
                                                        // bspline, forward-diff, continuity

}  // namespace facet::cli
