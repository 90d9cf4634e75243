// Viewing transformations from a reference point and normal, from look-at, and from angles.
#include "facet/xform/camera.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/xform/inverse.hpp"
#include "facet/xform/matrix_rows.hpp"
#include "facet/xform/transform3d.hpp"

namespace facet::xform {
namespace {

std::string vec_text(glm::dvec3 v) {
  return str_cat("(", v.x, ", ", v.y, ", ", v.z, ")");
}

}  // namespace

ViewBasis view_basis(glm::dvec3 vpn, glm::dvec3 vup, Trace* trace) {
  const double len = glm::length(vpn);
  if (!(len > 0) || !std::isfinite(len)) {
    throw_invalid_argument("view-plane normal", vec_text(vpn), "must be non-zero and finite");
  }
  const glm::dvec3 n = vpn / len;
  const glm::dvec3 side = glm::cross(vup, n);
  const double side_len = glm::length(side);
  if (!(side_len > 1e-12 * glm::length(vup)) || !std::isfinite(side_len)) {
    throw_invalid_argument("up vector", vec_text(vup),
                           "is zero or parallel to the line of sight, so it fixes no orientation");
  }
  const glm::dvec3 u = side / side_len;
  const glm::dvec3 v = glm::cross(n, u);
  trace_step(trace, "n", "n = VPN / |VPN| (points from the scene towards the viewer)",
             {{"x", n.x}, {"y", n.y}, {"z", n.z}});
  trace_step(trace, "u", "u = VUP x n / |VUP x n| (to the right)",
             {{"x", u.x}, {"y", u.y}, {"z", u.z}});
  trace_step(trace, "v", "v = n x u (up)", {{"x", v.x}, {"y", v.y}, {"z", v.z}});
  return {u, v, n};
}

glm::dmat4 view_matrix(glm::dvec3 vrp, glm::dvec3 vpn, glm::dvec3 vup, Trace* trace) {
  const ViewBasis b = view_basis(vpn, vup, trace);
  const glm::dmat4 r = rows4({b.u, 0}, {b.v, 0}, {b.n, 0}, {0, 0, 0, 1});
  trace_step(trace, "T", "T(-VRP) moves the view reference point to the origin",
             {{"tx", -vrp.x}, {"ty", -vrp.y}, {"tz", -vrp.z}});
  trace_step(trace, "R", "R has rows u, v, n: it turns the camera axes onto x, y, z");
  return r * translate(-vrp);
}

glm::dmat4 look_at(glm::dvec3 eye, glm::dvec3 at, glm::dvec3 up, Trace* trace) {
  if (eye == at) {
    throw_invalid_argument("eye", vec_text(eye),
                           "equals the point looked at, so there is no direction");
  }
  trace_step(trace, "VPN", "VPN = eye - at",
             {{"x", eye.x - at.x}, {"y", eye.y - at.y}, {"z", eye.z - at.z}});
  return view_matrix(eye, eye - at, up, trace);
}

glm::dmat4 yaw_pitch_roll_view(glm::dvec3 eye, double yaw, double pitch, double roll) {
  // The camera's placement is a rigid motion; its inverse is the view matrix.
  return rigid_inverse(translate(eye) * rotate_y(yaw) * rotate_x(pitch) * rotate_z(roll));
}

glm::dmat4 azimuth_elevation_twist_view(glm::dvec3 at, double distance, double azimuth,
                                        double elevation, double twist) {
  if (!(distance > 0)) throw_invalid_argument("distance", distance, "must be positive");
  return translate(glm::dvec3(0, 0, -distance)) * rotate_z(-twist) * rotate_x(elevation) *
         rotate_y(-azimuth) * translate(-at);
}

}  // namespace facet::xform
