// `facet trace bezier | bspline | forward-diff | continuity`: the curve algorithms' working, step
// by step: de Casteljau's triangle with the point, the tangent and the two halves; the knot span
// and the Cox–de Boor table of a B-spline; the forward-difference table of a polynomial; the
// derivatives either side of a join of two Bezier curves and the continuity they give.
#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "commands/matrix_text.hpp"
#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/bspline.hpp"
#include "facet/geom/continuity.hpp"
#include "facet/geom/polynomial_eval.hpp"

namespace facet::cli {
namespace {

// "x,y x,y …" or "x,y,z …": 2D or 3D points, all alike; 2D ones get z = 0.
struct CurvePoints {
  int dim = 2;
  std::vector<glm::dvec3> points;
};

CurvePoints parse_curve_points(const std::string& text, const char* option) {
  std::istringstream words(text);
  std::string first;
  words >> first;
  CurvePoints c;
  c.dim = std::count(first.begin(), first.end(), ',') == 2 ? 3 : 2;
  for (const std::vector<double>& p : parse_points(text, c.dim, option))
    c.points.push_back({p[0], p[1], c.dim == 3 ? p[2] : 0.0});
  return c;
}

std::vector<double> coords(glm::dvec3 p, int dim) {
  std::vector<double> v = {clean(p.x), clean(p.y)};
  if (dim == 3) v.push_back(clean(p.z));
  return v;
}

nlohmann::json coords_list(const std::vector<glm::dvec3>& points, int dim) {
  nlohmann::json out = nlohmann::json::array();
  for (const glm::dvec3& p : points) out.push_back(coords(p, dim));
  return out;
}

std::string tuples(const std::vector<glm::dvec3>& points, int dim) {
  std::string s;
  for (const glm::dvec3& p : points) s += (s.empty() ? "" : " ") + format_tuple(coords(p, dim));
  return s;
}

// "a,b,c" or "a b c": numbers.
std::vector<double> parse_list(const std::string& text, const char* option) {
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream in(spaced);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty()) throw_invalid_argument(option, text, "needs at least one number");
  return parse_numbers(words, option);
}

void check_u(double u, double lo, double hi) {
  if (!(u >= lo && u <= hi))
    throw_invalid_argument("--u", u, str_cat("must be in [", lo, ", ", hi, "]"));
}

void add_bezier(CLI::App& trace, Context& context) {
  struct Options {
    std::string points;
    double u = 0.5;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = trace.add_subcommand("bezier", "de Casteljau's algorithm on a Bezier curve");
  cmd->add_option("--points", o->points, "control points \"x,y[,z] …\"")->required();
  cmd->add_option("--u", o->u, "the parameter, in [0, 1] (default 0.5)");
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer("Example: facet trace bezier --points \"0,0 1,2 3,2 4,0\" --u 0.5");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      const CurvePoints c = parse_curve_points(o->points, "--points");
      check_u(o->u, 0, 1);
      const auto rows = geom::de_casteljau(c.points, o->u);
      const geom::BezierSplit split = geom::split_bezier(c.points, o->u);
      const glm::dvec3 point = rows.back().front(), tangent = geom::bezier_tangent(c.points, o->u);
      if (o->json) {
        nlohmann::json pyramid = nlohmann::json::array();
        for (const auto& row : rows) pyramid.push_back(coords_list(row, c.dim));
        print_json(context.out, {{"degree", c.points.size() - 1},
                                 {"u", o->u},
                                 {"table", pyramid},
                                 {"point", coords(point, c.dim)},
                                 {"tangent", coords(tangent, c.dim)},
                                 {"left", coords_list(split.left, c.dim)},
                                 {"right", coords_list(split.right, c.dim)}});
        return;
      }
      std::ostream& out = context.out;
      out << "de Casteljau at u = " << o->u << " (degree " << c.points.size() - 1
          << "): each row interpolates the one above by (1 - u) a + u b\n";
      for (std::size_t r = 0; r < rows.size(); ++r)
        out << "  r" << r << ": " << tuples(rows[r], c.dim) << "\n";
      out << "point: " << format_tuple(coords(point, c.dim)) << "\n";
      out << "tangent: " << format_tuple(coords(tangent, c.dim)) << "\n";
      out << "left half: " << tuples(split.left, c.dim) << "\n";
      out << "right half: " << tuples(split.right, c.dim) << "\n";
    };
  });
}

void add_bspline(CLI::App& trace, Context& context) {
  struct Options {
    int degree = 3;
    std::string knots, points, weights;
    double u = 0;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      trace.add_subcommand("bspline", "the Cox-de Boor basis and de Boor's point of a B-spline");
  cmd->add_option("--degree", o->degree, "the degree (default 3)");
  cmd->add_option("--knots", o->knots,
                  "the knot vector \"t0,t1,…\", points + degree + 1 of them (default: clamped "
                  "uniform on [0, 1])");
  cmd->add_option("--points", o->points, "control points \"x,y[,z] …\"")->required();
  cmd->add_option("--weights", o->weights, "NURBS weights \"w0,w1,…\", one per point");
  cmd->add_option("--u", o->u, "the parameter, in the domain [t_p, t_n]")->required();
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer(
      "Example: facet trace bspline --degree 3 --knots \"0,0,0,0,1,1,1,1\" --points \"0,0 1,2 3,2 "
      "4,0\" --u 0.5");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      const CurvePoints c = parse_curve_points(o->points, "--points");
      geom::BSpline s;
      s.degree = o->degree;
      s.points = c.points;
      const int n = static_cast<int>(c.points.size());
      if (o->degree < 1 || o->degree >= n)
        throw_invalid_argument("--degree", o->degree,
                               str_cat("must be in [1, ", n - 1, "] for ", n, " points"));
      s.knots =
          o->knots.empty() ? geom::clamped_knots(n, o->degree) : parse_list(o->knots, "--knots");
      if (!o->weights.empty()) s.weights = parse_list(o->weights, "--weights");
      s.validate();
      check_u(o->u, s.domain_start(), s.domain_end());
      const int span = geom::find_span(s.knots, s.degree, n, o->u);
      std::vector<std::vector<double>> table;
      const std::vector<double> basis =
          geom::basis_functions(s.knots, s.degree, span, o->u, &table);
      const glm::dvec3 point = geom::evaluate_bspline(s, o->u);
      if (o->json) {
        nlohmann::json rows = nlohmann::json::array();
        for (std::size_t r = 0; r < table.size(); ++r) {
          nlohmann::json row = nlohmann::json::array();
          for (std::size_t j = 0; j < table[r].size(); ++j) {
            row.push_back({{"i", span - static_cast<int>(r) + static_cast<int>(j)},
                           {"degree", r},
                           {"value", clean(table[r][j])}});
          }
          rows.push_back(row);
        }
        print_json(context.out, {{"degree", s.degree},
                                 {"knots", s.knots},
                                 {"u", o->u},
                                 {"span", span},
                                 {"interval",
                                  {s.knots[static_cast<std::size_t>(span)],
                                   s.knots[static_cast<std::size_t>(span) + 1]}},
                                 {"table", rows},
                                 {"basis", basis},
                                 {"point", coords(point, c.dim)}});
        return;
      }
      std::ostream& out = context.out;
      out << "knot span " << span << ": " << s.knots[static_cast<std::size_t>(span)]
          << " <= u = " << o->u << " < " << s.knots[static_cast<std::size_t>(span) + 1] << "\n";
      out << "Cox-de Boor table (N(i,r) for the basis functions that can be non-zero):\n";
      for (std::size_t r = 0; r < table.size(); ++r) {
        out << "  r" << r << ":";
        for (std::size_t j = 0; j < table[r].size(); ++j) {
          out << "  N(" << span - static_cast<int>(r) + static_cast<int>(j) << "," << r
              << ") = " << clean(table[r][j]);
        }
        out << "\n";
      }
      out << "point: " << format_tuple(coords(point, c.dim)) << "\n";
    };
  });
}

void add_forward_diff(CLI::App& trace, Context& context) {
  struct Options {
    std::string coeffs;
    double h = 0.1, u0 = 0;
    int steps = 10;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = trace.add_subcommand(
      "forward-diff", "Evaluate a polynomial at equal steps by forward differences");
  cmd->add_option("--coeffs", o->coeffs, "c0,c1,…,cn of c0 + c1 u + … + cn u^n")->required();
  cmd->add_option("--h", o->h, "the step (default 0.1)");
  cmd->add_option("--u0", o->u0, "the first parameter (default 0)");
  cmd->add_option("--steps", o->steps, "steps after the first value (default 10)");
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer("Example: facet trace forward-diff --coeffs \"1,3,2,1\" --h 0.1 --steps 10");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      const std::vector<double> c = parse_list(o->coeffs, "--coeffs");
      if (o->steps < 0 || o->steps > 10000)
        throw_invalid_argument("--steps", o->steps, "must be in [0, 10000]");
      const geom::ForwardDifferences f = geom::forward_differences(c, o->u0, o->h, o->steps);
      const double last = o->u0 + o->h * o->steps;
      if (o->json) {
        print_json(context.out, {{"coeffs", c},
                                 {"h", o->h},
                                 {"u0", o->u0},
                                 {"steps", o->steps},
                                 {"table", f.table},
                                 {"values", f.values},
                                 {"horner", geom::polynomial_horner(c, last)},
                                 {"point", f.values.back()}});
        return;
      }
      std::ostream& out = context.out;
      out << "forward differences of degree " << c.size() - 1 << ", u = " << o->u0 << " + k * "
          << o->h << "; each value adds the difference below it\n";
      for (std::size_t j = 0; j < f.table.size(); ++j) {
        out << "  d" << j << ":";
        for (double v : f.table[j]) out << " " << clean(v);
        out << "\n";
      }
      out << "point: p(" << last << ") = " << f.values.back()
          << " (Horner: " << geom::polynomial_horner(c, last) << ")\n";
    };
  });
}

void add_continuity(CLI::App& trace, Context& context) {
  struct Options {
    std::string a, b;
    double tolerance = 1e-9;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = trace.add_subcommand(
      "continuity", "C0, C1, C2 and G1 where one Bezier curve ends and the next begins");
  cmd->add_option("--a", o->a, "the first curve's control points \"x,y[,z] …\"")->required();
  cmd->add_option("--b", o->b, "the second curve's control points")->required();
  cmd->add_option("--tolerance", o->tolerance,
                  "relative tolerance of the comparisons (default 1e-9)");
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer("Example: facet trace continuity --a \"0,0 1,1 2,1 3,0\" --b \"3,0 4,-1 5,-1 6,0\"");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      const CurvePoints a = parse_curve_points(o->a, "--a");
      const CurvePoints b = parse_curve_points(o->b, "--b");
      if (a.dim != b.dim) throw_invalid_argument("--b", o->b, "must have --a's dimension");
      if (!(o->tolerance >= 0 && o->tolerance < 1))
        throw_invalid_argument("--tolerance", o->tolerance, "must be in [0, 1)");
      const geom::JoinContinuity j = geom::join_continuity(a.points, b.points, o->tolerance);
      const int dim = a.dim;
      if (o->json) {
        print_json(context.out, {{"c0", j.c0},
                                 {"c1", j.c1},
                                 {"c2", j.c2},
                                 {"g1", j.g1},
                                 {"point", coords(a.points.back(), dim)},
                                 {"gap", coords(j.gap, dim)},
                                 {"table",
                                  {{"d1", {coords(j.d1_a, dim), coords(j.d1_b, dim)}},
                                   {"d2", {coords(j.d2_a, dim), coords(j.d2_b, dim)}}}}});
        return;
      }
      std::ostream& out = context.out;
      const auto yes = [](bool v) { return v ? "yes" : "no"; };
      out << "join of a degree-" << a.points.size() - 1 << " and a degree-" << b.points.size() - 1
          << " Bezier curve at " << format_tuple(coords(a.points.back(), dim)) << "\n";
      out << "  gap b(0) - a(1): " << format_tuple(coords(j.gap, dim)) << "\n";
      out << "  a'(1) = " << format_tuple(coords(j.d1_a, dim))
          << ", b'(0) = " << format_tuple(coords(j.d1_b, dim)) << "\n";
      out << "  a''(1) = " << format_tuple(coords(j.d2_a, dim))
          << ", b''(0) = " << format_tuple(coords(j.d2_b, dim)) << "\n";
      out << "C0: " << yes(j.c0) << "  G1: " << yes(j.g1) << "  C1: " << yes(j.c1)
          << "  C2: " << yes(j.c2) << "\n";
    };
  });
}

}  // namespace

void add_trace_curves(CLI::App& trace, Context& context) {
  add_bezier(trace, context);
  add_bspline(trace, context);
  add_forward_diff(trace, context);
  add_continuity(trace, context);
}

}  // namespace facet::cli
