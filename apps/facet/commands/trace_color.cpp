// `facet trace ALGORITHM ...`: runs an algorithm and prints its worked solution, step by step.
// Each traced algorithm is a subcommand of `trace`, registered here; `trace color` lives here too.
#include <memory>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "facet/core/color_convert.hpp"
#include "facet/core/error.hpp"

namespace facet::cli {
namespace {

std::string model_list() {
  std::string names;
  for (ColorModel m : all_color_models()) {
    if (!names.empty()) names += ", ";
    names += to_string(m);
  }
  return names;
}

ColorModel model_option(const std::string& name, const char* option) {
  if (auto m = parse_color_model(name)) return *m;
  throw_invalid_argument(option, name, "unknown colour model (one of " + model_list() + ")");
}

nlohmann::json named_values(ColorModel model, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  const auto names = component_names(model);
  for (std::size_t i = 0; i < v.size() && i < names.size(); ++i) j[names[i]] = v[i];
  return j;
}

std::string describe(ColorModel model, const std::vector<double>& v) {
  std::string s = std::string(to_string(model)) + " (";
  const auto names = component_names(model);
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += (i ? ", " : "") + std::string(names[i]) + " = " + format_number(v[i]);
  }
  return s + ")";
}

void add_color(CLI::App& parent, Context& context) {
  struct Options {
    std::string from;
    std::string to;
    std::vector<std::string> values;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = parent.add_subcommand(
      "color", "Convert a colour between models, showing every intermediate step");
  cmd->add_option("--from", options->from, "model of the input: " + model_list())->required();
  cmd->add_option("--to", options->to, "model to convert to")->required();
  cmd->add_option("values", options->values,
                  "the components, as separate numbers or comma-separated (use -- before "
                  "negative values)")
      ->required();
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->footer(
      "Ranges: rgb, linear-rgb, cmy, cmyk in [0,1]; hsv and hls hue in degrees [0,360];\n"
      "yiq Y in [0,1], I, Q signed; xyz in [0,2]; xyy x, y in [0,1]; lab L* in [0,100].\n"
      "Example: facet trace color --from rgb --to hsv 0.2 0.4 0.6");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      const ColorModel from = model_option(options->from, "--from");
      const ColorModel to = model_option(options->to, "--to");
      const std::vector<double> input = parse_numbers(options->values, "colour component");
      Trace trace;
      const std::vector<double> result = convert_color(from, to, input, &trace);
      if (options->json) {
        const nlohmann::json steps = steps_to_json(trace);
        print_json(context.out, {{"from", to_string(from)},
                                 {"to", to_string(to)},
                                 {"input", named_values(from, input)},
                                 {"steps", steps},
                                 {"result", named_values(to, result)}});
        return;
      }
      context.out << "convert " << describe(from, input) << " to " << to_string(to) << "\n";
      print_steps(context.out, trace, "  ");
      context.out << "result: " << describe(to, result) << "\n";
    };
  });
}

}  // namespace

void add_trace_command(CLI::App& app, Context& context) {
  CLI::App* trace =
      app.add_subcommand("trace", "Run an algorithm and print its steps as a worked solution");
  trace->require_subcommand(1);
  add_color(*trace, context);
  add_trace_transform(*trace, context);
  add_trace_project(*trace, context);
  add_trace_view(*trace, context);
  add_trace_clip(*trace, context);
  add_trace_raster(*trace, context);
  add_trace_curves(*trace, context);
  add_trace_hsr(*trace, context);
}

}  // namespace facet::cli
