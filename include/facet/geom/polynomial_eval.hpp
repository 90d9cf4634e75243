// Evaluating a polynomial p(u) = c0 + c1·u + … + cn·uⁿ at many equally spaced u, the ways the
// texts compare: directly (each power computed), by Horner's rule
// p(u) = c0 + u(c1 + u(c2 + … + u·cn)) (n multiplications), and by forward differences: with
// Δ⁰p_k = p(u_k) and Δ^(j+1)p_k = Δ^j p_(k+1) − Δ^j p_k, the n-th difference of a degree-n
// polynomial is constant, so after the first n + 1 values every next one costs n additions.
#pragma once

#include <span>
#include <vector>

namespace facet::geom {

double polynomial_direct(std::span<const double> c, double u);
double polynomial_horner(std::span<const double> c, double u);

// The forward-difference table of p at u = u0 + k·h: row j holds Δ^j p_k for every k in
// 0 … steps − j (row 0 the values themselves), for j up to the degree; the table's first column
// starts the recurrence. Throws kInvalidArgument for no coefficients or steps < 0.
struct ForwardDifferences {
  std::vector<std::vector<double>> table;  // table[j][k] = Δ^j p_k
  std::vector<double> values;              // p(u0 + k·h), k = 0 … steps, by additions only
};
ForwardDifferences forward_differences(std::span<const double> c, double u0, double h, int steps);

}  // namespace facet::geom
