// The three derivations of rotation about an arbitrary axis.
#include "facet/xform/axis_rotation.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "facet/core/error.hpp"
#include "facet/xform/matrix_rows.hpp"
#include "facet/xform/transform3d.hpp"

namespace facet::xform {
namespace {

glm::dvec3 unit_axis(glm::dvec3 v, const char* what) {
  const double len = glm::length(v);
  if (!(len > 0) || !std::isfinite(len)) {
    throw_invalid_argument(what, str_cat("(", v.x, ", ", v.y, ", ", v.z, ")"),
                           "the axis must have a non-zero, finite length");
  }
  return v / len;
}

glm::dmat4 embed(const glm::dmat3& r) {
  return glm::dmat4(r);
}

}  // namespace

glm::dmat4 rotate_axis_composed(double radians, glm::dvec3 p1, glm::dvec3 p2, Trace* trace) {
  const glm::dvec3 u = unit_axis(p2 - p1, "axis p2 - p1");
  const double a = u.x, b = u.y, c = u.z;
  const double d = std::sqrt(b * b + c * c);
  trace_step(trace, "axis", "unit vector u = (p2 - p1) / |p2 - p1|, d = sqrt(b^2 + c^2)",
             {{"a", a}, {"b", b}, {"c", c}, {"d", d}});
  // Rx(α) with cos α = c/d, sin α = b/d turns u into the xz plane; when the axis already lies
  // along x (d = 0) no turn is needed.
  const glm::dmat4 rx =
      d > 0 ? rows4({1, 0, 0, 0}, {0, c / d, -b / d, 0}, {0, b / d, c / d, 0}, {0, 0, 0, 1})
            : glm::dmat4(1.0);
  // Ry(β) with cos β = d, sin β = −a takes (a, 0, d) onto the z axis.
  const glm::dmat4 ry = rows4({d, 0, -a, 0}, {0, 1, 0, 0}, {a, 0, d, 0}, {0, 0, 0, 1});
  trace_step(trace, "Rx(alpha)",
             "cos alpha = c/d, sin alpha = b/d: turns the axis into the xz plane",
             {{"cos", d > 0 ? c / d : 1}, {"sin", d > 0 ? b / d : 0}});
  trace_step(trace, "Ry(beta)", "cos beta = d, sin beta = -a: turns it onto the z axis",
             {{"cos", d}, {"sin", -a}});
  trace_step(trace, "Rz(theta)", "rotate about z",
             {{"theta_deg", radians * 180 / std::numbers::pi}});
  // Rx and Ry are rotations, so their inverses are their transposes.
  return translate(p1) * glm::transpose(rx) * glm::transpose(ry) * rotate_z(radians) * ry * rx *
         translate(-p1);
}

glm::dmat4 rotate_axis_basis(double radians, glm::dvec3 p1, glm::dvec3 p2) {
  const glm::dvec3 u = unit_axis(p2 - p1, "axis p2 - p1");
  // Any vector not parallel to u gives a perpendicular through the cross product; the axis
  // with the smallest component of u is the farthest from parallel.
  const glm::dvec3 helper = std::abs(u.x) <= std::abs(u.y) && std::abs(u.x) <= std::abs(u.z)
                                ? glm::dvec3(1, 0, 0)
                            : std::abs(u.y) <= std::abs(u.z) ? glm::dvec3(0, 1, 0)
                                                             : glm::dvec3(0, 0, 1);
  const glm::dvec3 e1 = glm::normalize(glm::cross(helper, u));
  const glm::dvec3 e2 = glm::cross(u, e1);  // (e1, e2, u) is right-handed and orthonormal
  const glm::dmat4 basis(glm::dvec4(e1, 0), glm::dvec4(e2, 0), glm::dvec4(u, 0),
                         glm::dvec4(0, 0, 0, 1));
  return translate(p1) * basis * rotate_z(radians) * glm::transpose(basis) * translate(-p1);
}

glm::dmat3 rodrigues(double radians, glm::dvec3 axis) {
  const glm::dvec3 u = unit_axis(axis, "axis");
  const double c = std::cos(radians), s = std::sin(radians);
  const glm::dmat3 cross = rows3({0, -u.z, u.y}, {u.z, 0, -u.x}, {-u.y, u.x, 0});
  return c * glm::dmat3(1.0) + s * cross + (1 - c) * glm::outerProduct(u, u);
}

glm::dmat4 rotate_axis(double radians, glm::dvec3 axis) {
  return embed(rodrigues(radians, axis));
}

}  // namespace facet::xform
