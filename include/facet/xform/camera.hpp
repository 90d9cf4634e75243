// Viewing transformations: from world coordinates to eye coordinates, where the camera sits at
// the origin looking down −z with y up.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "facet/core/trace.hpp"

namespace facet::xform {

// The camera's axes in world coordinates: u to the right, v up, n backwards (towards the viewer).
struct ViewBasis {
  glm::dvec3 u, v, n;
};

// PHIGS/GKS viewing: n = VPN/|VPN|, u = VUP × n / |VUP × n|, v = n × u. Throws for a zero VPN or a
// VUP parallel to it.
ViewBasis view_basis(glm::dvec3 vpn, glm::dvec3 vup, Trace* trace = nullptr);

// M = R·T(−VRP), with R's rows u, v and n.
glm::dmat4 view_matrix(glm::dvec3 vrp, glm::dvec3 vpn, glm::dvec3 vup, Trace* trace = nullptr);

// gluLookAt: the view matrix with VRP = eye, VPN = eye − at. Throws when eye = at or up is
// parallel to the line of sight.
glm::dmat4 look_at(glm::dvec3 eye, glm::dvec3 at, glm::dvec3 up, Trace* trace = nullptr);

// A camera at `eye` turned by yaw (about its y axis, positive to the left), then pitch (about its
// x axis, positive up), then roll (about its z axis): the view matrix is the inverse of
// T(eye)·Ry(yaw)·Rx(pitch)·Rz(roll). All zero looks down −z.
glm::dmat4 yaw_pitch_roll_view(glm::dvec3 eye, double yaw, double pitch, double roll);

// A camera on a sphere of radius `distance` around `at`: azimuth about y measured from +z
// towards +x, elevation above the xz plane, then twist about the line of sight:
// V = T(0, 0, −distance)·Rz(−twist)·Rx(elevation)·Ry(−azimuth)·T(−at).
glm::dmat4 azimuth_elevation_twist_view(glm::dvec3 at, double distance, double azimuth,
                                        double elevation, double twist);

}  // namespace facet::xform
