// `facet trace transform`: applies transformation operations in order to a set of points and
// prints each matrix, the composite and the transformed points, as a worked solution does.
// Either convention can be printed: column vectors (p' = M·p, composite Mn···M1) or the row
// vectors of many textbooks (p' = p·M, composite M1···Mn, every matrix transposed).
#include <memory>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "commands/matrix_text.hpp"
#include "commands/options.hpp"
#include "commands/transform_ops.hpp"
#include "facet/core/error.hpp"

namespace facet::cli {
namespace {

std::string point_name(std::size_t i) {
  return i < 26 ? std::string(1, static_cast<char>('A' + i)) : "P" + std::to_string(i + 1);
}

struct Solution {
  std::vector<Rows> steps;  // each operation's matrix in the printed convention
  Rows composite;
  std::vector<std::vector<double>> points;  // transformed, Cartesian
};

template <int N>
Solution solve(const std::vector<TransformOp>& ops, const std::vector<std::vector<double>>& input,
               bool row_convention) {
  using Mat = glm::mat<N + 1, N + 1, double>;
  using Vec = glm::vec<N + 1, double>;
  Solution s;
  Mat composite(1.0);
  for (const TransformOp& op : ops) {
    Mat m;
    if constexpr (N == 2) {
      m = op.m2;
    } else {
      m = op.m3;
    }
    composite = m * composite;  // the operation given later is applied later
    s.steps.push_back(matrix_rows(row_convention ? glm::transpose(m) : m));
  }
  s.composite = matrix_rows(row_convention ? glm::transpose(composite) : composite);
  for (const auto& p : input) {
    Vec h(1.0);
    for (int i = 0; i < N; ++i) h[i] = p[i];
    const Vec q = composite * h;
    if (q[N] == 0) {
      throw Error(ErrorKind::kInvalidArgument,
                  "the composite maps a point to infinity (w = 0); it is not an affine transform");
    }
    std::vector<double> out(N);
    for (int i = 0; i < N; ++i) out[i] = clean(q[i] / q[N]);
    s.points.push_back(out);
  }
  return s;
}

}  // namespace

void add_trace_transform(CLI::App& parent, Context& context) {
  struct Options {
    int dim = 2;
    std::string points;
    std::vector<std::string> ops;
    std::string convention = "column";
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = parent.add_subcommand(
      "transform", "Apply 2D or 3D transformations to points, showing every matrix");
  cmd->add_option("--dim", options->dim, "2 or 3 (default 2)");
  cmd->add_option("--points", options->points, "the points: \"x,y x,y ...\" or \"x,y,z ...\"")
      ->required();
  cmd->add_option("--op", options->ops, "an operation, applied in the order given (repeatable)")
      ->required();
  cmd->add_option("--convention", options->convention,
                  "column (p' = M p, the default) or row (p' = p M, matrices transposed)");
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->footer(
      "Operations:\n"
      "  translate TX TY [TZ]             scale SX SY [SZ] [about X,Y[,Z]]\n"
      "  rotate DEG [about X,Y]   (2D)    rotate DEG axis x|y|z | axis X1,Y1,Z1 X2,Y2,Z2  (3D)\n"
      "  shear x|y A [REF]        (2D)    shear x|y|z A B  (3D)\n"
      "  reflect x|y|origin|y=x|y=-x|line M B  (2D)\n"
      "  reflect xy|yz|zx|origin|plane NX,NY,NZ D  (3D)\n"
      "  matrix a,b,c,...  (9 or 16 values, row by row, in the chosen convention)\n"
      "Example: facet trace transform --points \"4,5 8,10 8,2\" --op \"scale 2 3\"");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      if (options->dim != 2 && options->dim != 3) {
        throw_invalid_argument("--dim", options->dim, "must be 2 or 3");
      }
      if (options->convention != "column" && options->convention != "row") {
        throw_invalid_argument("--convention", options->convention, "must be column or row");
      }
      const bool row = options->convention == "row";
      const auto input = parse_points(options->points, options->dim, "--points");
      std::vector<TransformOp> ops;
      for (const std::string& text : options->ops) {
        ops.push_back(parse_transform_op(text, options->dim, row));
      }
      const Solution s = options->dim == 2 ? solve<2>(ops, input, row) : solve<3>(ops, input, row);

      if (options->json) {
        nlohmann::json steps = nlohmann::json::array();
        for (std::size_t i = 0; i < ops.size(); ++i) {
          nlohmann::json derivation = nlohmann::json::array();
          for (const TraceStep& d : ops[i].derivation.steps()) derivation.push_back(to_text(d));
          steps.push_back(
              {{"op", ops[i].text}, {"matrix", s.steps[i]}, {"derivation", derivation}});
        }
        print_json(context.out, {{"dim", options->dim},
                                 {"convention", options->convention},
                                 {"input", input},
                                 {"steps", steps},
                                 {"matrix", s.composite},
                                 {"points", s.points}});
        return;
      }
      std::ostream& out = context.out;
      out << (row ? "row vectors: p' = p M, so the composite is M = M1 M2 ... Mn\n"
                  : "column vectors: p' = M p, so the composite is M = Mn ... M2 M1\n");
      out << "points:";
      for (std::size_t i = 0; i < input.size(); ++i) {
        out << " " << point_name(i) << format_tuple(input[i]);
      }
      out << "\n";
      for (std::size_t i = 0; i < ops.size(); ++i) {
        out << "M" << i + 1 << ": " << ops[i].text << "\n";
        for (const TraceStep& d : ops[i].derivation.steps()) out << "  " << to_text(d) << "\n";
        out << format_rows(s.steps[i], "  ");
      }
      out << "composite M:\n" << format_rows(s.composite, "  ");
      out << "transformed points:\n";
      for (std::size_t i = 0; i < input.size(); ++i) {
        out << "  " << point_name(i) << format_tuple(input[i]) << " -> " << point_name(i) << "'"
            << format_tuple(s.points[i]) << "\n";
      }
    };
  });
}

}  // namespace facet::cli
