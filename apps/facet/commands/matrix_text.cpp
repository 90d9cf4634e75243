// Text layout of matrices and tuples, and parsing of coordinate lists.
#include "commands/matrix_text.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/core/trace.hpp"

namespace facet::cli {

double clean(double v) noexcept {
  return std::abs(v) < 1e-12 ? 0.0 : v;
}

std::string format_rows(const Rows& rows, const std::string& indent) {
  std::vector<std::vector<std::string>> cells;
  std::size_t width = 1;
  for (const auto& row : rows) {
    auto& out = cells.emplace_back();
    for (double v : row) {
      out.push_back(format_number(clean(v)));
      width = std::max(width, out.back().size());
    }
  }
  std::string text;
  for (const auto& row : cells) {
    text += indent + "[";
    for (const std::string& cell : row) text += " " + std::string(width - cell.size(), ' ') + cell;
    text += " ]\n";
  }
  return text;
}

std::string format_tuple(const std::vector<double>& values) {
  std::string s = "(";
  for (std::size_t i = 0; i < values.size(); ++i) {
    s += (i ? ", " : "") + format_number(clean(values[i]));
  }
  return s + ")";
}

std::vector<std::vector<double>> parse_points(const std::string& text, int dim,
                                              const char* option) {
  std::vector<std::vector<double>> points;
  std::istringstream words(text);
  std::string word;
  while (words >> word) {
    std::vector<double> p = parse_numbers({word}, option);
    if (static_cast<int>(p.size()) != dim) {
      throw_invalid_argument(option, word, str_cat("a point needs ", dim, " coordinates"));
    }
    points.push_back(std::move(p));
  }
  if (points.empty()) throw_invalid_argument(option, text, "no points given");
  return points;
}

glm::dvec3 parse_vec3(const std::string& text, const char* option) {
  const auto p = parse_points(text, 3, option);
  if (p.size() != 1) throw_invalid_argument(option, text, "expected one X,Y,Z triple");
  return {p[0][0], p[0][1], p[0][2]};
}

}  // namespace facet::cli
