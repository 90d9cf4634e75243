// Parsing of option values that CLI11 hands over as strings.
#include "commands/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string_view>

#include "commands/matrix_text.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_limits.hpp"

namespace facet::cli {

namespace {

// A run of 1 to 9 decimal digits (so it fits an int), or nothing.
std::optional<int> small_number(std::string_view digits) {
  if (digits.empty() || digits.size() > 9) return std::nullopt;
  int v = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  return v;
}

}  // namespace

Size parse_size(const std::string& text, const char* option) {
  const std::size_t x = text.find_first_of("xX");
  const auto w = small_number(std::string_view(text).substr(0, x));
  const auto h =
      x == std::string::npos ? std::nullopt : small_number(std::string_view(text).substr(x + 1));
  if (!w || !h) throw_invalid_argument(option, text, "expected WIDTHxHEIGHT, e.g. 640x480");
  const Size size{*w, *h};
  try {
    check_image_size(size.width, size.height);
  } catch (const Error& e) {
    throw Error(ErrorKind::kInvalidArgument, str_cat(option, ": ", e.what()));
  }
  return size;
}

std::vector<double> parse_numbers(const std::vector<std::string>& args, const char* what) {
  std::vector<double> values;
  for (const std::string& arg : args) {
    std::size_t start = 0;
    while (start <= arg.size()) {
      const std::size_t comma = std::min(arg.find(',', start), arg.size());
      const std::string token = arg.substr(start, comma - start);
      start = comma + 1;
      if (token.empty()) {
        if (comma == arg.size() && !values.empty()) break;  // a trailing comma
        throw_invalid_argument(what, arg, "empty value");
      }
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(v)) {
        throw_invalid_argument(what, token, "not a finite number");
      }
      values.push_back(v);
    }
  }
  return values;
}

void print_json(std::ostream& out, const nlohmann::json& value) {
  out << value.dump(2) << "\n";
}

nlohmann::json steps_to_json(const Trace& trace) {
  nlohmann::json steps = nlohmann::json::array();
  for (const TraceStep& s : trace.steps()) {
    nlohmann::json values = nlohmann::json::object();
    for (const TraceValue& v : s.values) values[v.name] = clean(v.value);
    steps.push_back({{"label", s.label}, {"detail", s.detail}, {"values", values}});
  }
  return steps;
}

void print_steps(std::ostream& out, const Trace& trace, const std::string& indent) {
  int n = 0;
  for (const TraceStep& s : trace.steps()) out << indent << ++n << ". " << to_text(s) << "\n";
}

}  // namespace facet::cli
