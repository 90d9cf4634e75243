// Printing matrices and points the way a worked solution shows them, and parsing the point and
// vector lists the trace commands take ("x,y x,y …").
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace facet::cli {

using Rows = std::vector<std::vector<double>>;

// Rounding noise (|v| < 1e-12, as cos 90° leaves) is shown as 0.
double clean(double v) noexcept;

template <int C, int R>
Rows matrix_rows(const glm::mat<C, R, double>& m) {
  Rows rows(R, std::vector<double>(C));
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) rows[r][c] = clean(m[c][r]);
  return rows;
}

// Right-aligned columns, one "[ … ]" line per row, each line starting with `indent`.
std::string format_rows(const Rows& rows, const std::string& indent);
// "(1, 2.5, 0)"
std::string format_tuple(const std::vector<double>& values);

// Points separated by spaces, coordinates by commas; each must have `dim` coordinates.
// Throws kInvalidArgument naming `option`.
std::vector<std::vector<double>> parse_points(const std::string& text, int dim, const char* option);
glm::dvec3 parse_vec3(const std::string& text, const char* option);

}  // namespace facet::cli
