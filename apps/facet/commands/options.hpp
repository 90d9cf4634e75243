// Option parsing shared by the subcommands: sizes, number lists and JSON output.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "facet/core/trace.hpp"

namespace facet::cli {

struct Size {
  int width = 0;
  int height = 0;
};

// "WxH" (e.g. 640x480), checked against the image limits. Throws kInvalidArgument naming
// `option`.
Size parse_size(const std::string& text, const char* option);

// Numbers given as separate arguments, comma-separated, or both: {"0.2,0.4", "0.6"}.
std::vector<double> parse_numbers(const std::vector<std::string>& args, const char* what);

void print_json(std::ostream& out, const nlohmann::json& value);

// A trace's steps as [{"label", "detail", "values": {name: value}}], rounding noise cleaned.
nlohmann::json steps_to_json(const Trace& trace);
// One line per step, numbered from 1 and indented by `indent`.
void print_steps(std::ostream& out, const Trace& trace, const std::string& indent);

}  // namespace facet::cli
