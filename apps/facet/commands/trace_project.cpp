// `facet trace project`: builds a named projection, applies it to points, and prints the
// matrix, the homogeneous results, the divided points and — for perspective projections — the
// vanishing points of the principal axes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "commands/matrix_text.hpp"
#include "commands/options.hpp"
#include "degrees.hpp"
#include "facet/core/error.hpp"
#include "facet/core/trace.hpp"
#include "facet/xform/classical_views.hpp"
#include "facet/xform/projection.hpp"

namespace facet::cli {
namespace {

struct Options {
  std::string proj;
  std::string box = "-1,1,-1,1,1,10";
  double fovy = 60, aspect = 1, near = 1, far = 10;
  double d = -1;
  std::optional<double> theta, phi, alpha;
  double fz = 0.5, fx = 0.8, fy = 0.9;
  std::string points;
  bool json = false;
};

const char* const kProjections =
    "ortho, frustum, perspective, simple, oblique, cavalier, cabinet, isometric, dimetric, "
    "trimetric, axonometric, front, top, side, one-point, two-point, three-point";

// The matrix and a line describing the parameters actually used.
std::pair<glm::dmat4, std::string> build(const Options& o) {
  using namespace xform;
  const std::string& p = o.proj;
  auto box = [&] {
    const auto b = parse_points(o.box, 6, "--box");
    return b[0];
  };
  if (p == "ortho" || p == "frustum") {
    const auto b = box();
    return {p == "ortho" ? ortho(b[0], b[1], b[2], b[3], b[4], b[5])
                         : frustum(b[0], b[1], b[2], b[3], b[4], b[5]),
            str_cat(p, " left ", b[0], " right ", b[1], " bottom ", b[2], " top ", b[3], " near ",
                    b[4], " far ", b[5])};
  }
  if (p == "perspective") {
    return {perspective(o.fovy * kDegree, o.aspect, o.near, o.far),
            str_cat("perspective fovy ", o.fovy, " deg, aspect ", o.aspect, ", near ", o.near,
                    ", far ", o.far)};
  }
  if (p == "simple") {
    return {simple_perspective(o.d),
            str_cat("simple perspective: centre of projection at the origin, plane z = ", o.d)};
  }
  if (p == "oblique" || p == "cavalier" || p == "cabinet") {
    const double phi = o.phi.value_or(45);
    if (p == "oblique") {
      const double alpha = o.alpha.value_or(45);
      return {oblique(alpha * kDegree, phi * kDegree),
              str_cat("oblique alpha ", alpha, " deg, phi ", phi, " deg")};
    }
    return {p == "cavalier" ? cavalier(phi * kDegree) : cabinet(phi * kDegree),
            str_cat(p, " (", p == "cavalier" ? "tan alpha = 1" : "tan alpha = 2", "), phi ", phi,
                    " deg")};
  }
  if (p == "isometric" || p == "dimetric" || p == "trimetric" || p == "axonometric") {
    AxonometricAngles a{};
    if (p == "isometric") a = isometric_angles();
    if (p == "dimetric") a = dimetric_angles(o.fz);
    if (p == "trimetric") a = trimetric_angles(o.fx, o.fy);
    if (p == "axonometric") a = {o.theta.value_or(30) * kDegree, o.phi.value_or(20) * kDegree};
    return {axonometric(a.theta_y, a.phi_x),
            str_cat(p, ": rotate y by theta = ", format_number(a.theta_y / kDegree),
                    " deg, then x by phi = ", format_number(a.phi_x / kDegree),
                    " deg, project onto z = 0")};
  }
  if (p == "front") return {multiview(Multiview::kFront), "front view (seen from +z)"};
  if (p == "top") return {multiview(Multiview::kTop), "top view (seen from +y)"};
  if (p == "side") return {multiview(Multiview::kSide), "side view (seen from +x)"};
  if (p == "one-point" || p == "two-point" || p == "three-point") {
    const double theta = p == "one-point" ? 0 : o.theta.value_or(30);
    const double phi = p == "three-point" ? o.phi.value_or(20) : 0;
    return {n_point_perspective(o.d, theta * kDegree, phi * kDegree),
            str_cat(p, " perspective: rotate y by ", theta, " deg, x by ", phi,
                    " deg, project from the origin onto z = ", o.d)};
  }
  throw_invalid_argument("--proj", p,
                         std::string("unknown projection (one of ") + kProjections + ")");
}

}  // namespace

void add_trace_project(CLI::App& parent, Context& context) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = parent.add_subcommand(
      "project", "Project points, showing the matrix, homogeneous results and vanishing points");
  cmd->add_option("--proj", o->proj, kProjections)->required();
  cmd->add_option("--box", o->box, "L,R,B,T,N,F for ortho and frustum");
  cmd->add_option("--fovy", o->fovy, "perspective: field of view in degrees (default 60)");
  cmd->add_option("--aspect", o->aspect, "perspective: width / height (default 1)");
  cmd->add_option("--near", o->near, "perspective: near distance (default 1)");
  cmd->add_option("--far", o->far, "perspective: far distance (default 10)");
  cmd->add_option("--d", o->d,
                  "simple and n-point perspective: projection plane z = d (default -1)");
  cmd->add_option("--theta", o->theta, "degrees about y: axonometric, two- and three-point");
  cmd->add_option("--phi", o->phi,
                  "degrees: about x (axonometric, three-point) or the oblique angle");
  cmd->add_option("--alpha", o->alpha, "oblique: projector angle with the plane, degrees (45)");
  cmd->add_option("--fz", o->fz, "dimetric: foreshortening of z (default 0.5)");
  cmd->add_option("--fx", o->fx, "trimetric: foreshortening of x (default 0.8)");
  cmd->add_option("--fy", o->fy, "trimetric: foreshortening of y (default 0.9)");
  cmd->add_option("--points", o->points, "the points \"x,y,z ...\"")->required();
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer(
      "Example: facet trace project --proj two-point --theta 30 --points \"1,0,-2 0,1,-3\"");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      const auto points = parse_points(o->points, 3, "--points");
      const auto [m, description] = build(*o);
      std::vector<std::vector<double>> homogeneous, divided;
      for (const auto& p : points) {
        const glm::dvec4 h = m * glm::dvec4(p[0], p[1], p[2], 1);
        homogeneous.push_back({clean(h.x), clean(h.y), clean(h.z), clean(h.w)});
        if (h.w == 0) {
          divided.emplace_back();  // at infinity: the point lies in the plane of the COP
        } else {
          divided.push_back({clean(h.x / h.w), clean(h.y / h.w), clean(h.z / h.w)});
        }
      }
      nlohmann::json vanishing = nlohmann::json::object();
      const char* const kAxes[3] = {"x", "y", "z"};
      for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 dir(0);
        dir[axis] = 1;
        const auto vp = xform::vanishing_point(m, dir);
        vanishing[kAxes[axis]] =
            vp ? nlohmann::json::array({clean(vp->x), clean(vp->y)}) : nlohmann::json(nullptr);
      }
      if (o->json) {
        print_json(context.out, {{"projection", o->proj},
                                 {"description", description},
                                 {"matrix", matrix_rows(m)},
                                 {"homogeneous", homogeneous},
                                 {"points", divided},
                                 {"vanishing_points", vanishing}});
        return;
      }
      std::ostream& out = context.out;
      out << description << "\nmatrix:\n" << format_rows(matrix_rows(m), "  ");
      for (std::size_t i = 0; i < points.size(); ++i) {
        out << "  " << format_tuple(points[i]) << " -> homogeneous " << format_tuple(homogeneous[i])
            << " -> "
            << (divided[i].empty() ? std::string("at infinity (w = 0)") : format_tuple(divided[i]))
            << "\n";
      }
      out << "vanishing points of the principal axes:";
      for (const char* a : kAxes) {
        const auto& vp = vanishing[a];
        out << "  " << a << ": "
            << (vp.is_null() ? std::string("none")
                             : format_tuple({vp[0].get<double>(), vp[1].get<double>()}));
      }
      out << "\n";
    };
  });
}

}  // namespace facet::cli
