// Polynomial evaluation strategies (polynomial_eval.hpp).
#include "facet/geom/polynomial_eval.hpp"

#include <cmath>

#include "facet/core/error.hpp"

namespace facet::geom {

double polynomial_direct(std::span<const double> c, double u) {
  double sum = 0;
  for (std::size_t k = 0; k < c.size(); ++k) sum += c[k] * std::pow(u, static_cast<double>(k));
  return sum;
}

double polynomial_horner(std::span<const double> c, double u) {
  double sum = 0;
  for (std::size_t k = c.size(); k-- > 0;) sum = sum * u + c[k];
  return sum;
}

ForwardDifferences forward_differences(std::span<const double> c, double u0, double h, int steps) {
  if (c.empty()) throw Error(ErrorKind::kInvalidArgument, "forward differences: no coefficients");
  if (steps < 0 || steps > 1000000)
    throw_invalid_argument("steps", steps, "must be in [0, 1000000]");
  const std::size_t degree = c.size() - 1;
  ForwardDifferences f;
  // The starting column from the first degree + 1 values.
  std::vector<double> start(degree + 1);
  for (std::size_t k = 0; k <= degree; ++k)
    start[k] = polynomial_horner(c, u0 + static_cast<double>(k) * h);
  std::vector<double> column(degree + 1);  // Δ^j p_0
  std::vector<double> row = start;
  for (std::size_t j = 0; j <= degree; ++j) {
    column[j] = row[0];
    for (std::size_t k = 0; k + 1 < row.size(); ++k) row[k] = row[k + 1] - row[k];
    row.pop_back();
  }
  // The recurrence: each step adds Δ^(j+1) into Δ^j, from the top row down.
  f.table.assign(degree + 1, {});
  std::vector<double> d = column;
  for (int k = 0; k <= steps; ++k) {
    for (std::size_t j = 0; j <= degree; ++j) {
      if (static_cast<int>(j) <= steps - k) f.table[j].push_back(d[j]);
    }
    f.values.push_back(d[0]);
    for (std::size_t j = 0; j < degree; ++j) d[j] += d[j + 1];
  }
  return f;
}

}  // namespace facet::geom
