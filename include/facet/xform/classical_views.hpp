// The classical views: multiview orthographic, axonometric (isometric, dimetric, trimetric),
// oblique (cavalier, cabinet), and one-, two- and three-point perspective with their vanishing
// points. Parallel views here project onto the plane z = 0 and keep nothing of z; they are the
// textbook planar projections, to be followed by a window-to-viewport mapping.
#pragma once

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace facet::xform {

// The orthographic projection onto z = 0.
glm::dmat4 orthographic_z0();

enum class Multiview { kFront, kTop, kSide };
// front: seen from +z (x right, y up); top: seen from +y (x right, −z up); side: seen from +x
// (−z right, y up).
glm::dmat4 multiview(Multiview view);

// Oblique projection: a point on the z axis at depth z lands at L·z·(cos φ, sin φ) with
// L = 1 / tan α, α the angle between the projectors and the projection plane.
glm::dmat4 oblique(double alpha, double phi);
glm::dmat4 cavalier(double phi);  // α = 45°: depth drawn at full length
glm::dmat4 cabinet(double phi);   // tan α = 2: depth drawn at half length

// Axonometric projection: rotate about y by θ, then about x by φ, then project onto z = 0.
glm::dmat4 axonometric(double theta_y, double phi_x);
// The foreshortening factors (fx, fy, fz): lengths of the projected unit axis vectors.
glm::dvec3 foreshortening(const glm::dmat4& projection);

struct AxonometricAngles {
  double theta_y;  // radians
  double phi_x;
};
// Isometric: all three factors √(2/3) (θ = 45°, φ = 35.26°).
AxonometricAngles isometric_angles();
// Dimetric with fx = fy and the given fz ∈ (0, √2): sin²φ = fz²/2, sin²θ = fz²/(2 − fz²).
AxonometricAngles dimetric_angles(double fz);
// Trimetric from the factors of x and y (fz follows from fx² + fy² + fz² = 2): cos²φ = fy²,
// cos²θ = (fx² + fy² − 1)/fy². Throws when no rotation gives them.
AxonometricAngles trimetric_angles(double fx, double fy);

// Perspective from the centre of projection at the origin onto the plane z = d, of the scene
// turned about y by θ and then about x by φ: one-point (θ = φ = 0), two-point (φ = 0), three-point.
glm::dmat4 n_point_perspective(double d, double theta_y, double phi_x);

// Where lines of direction `direction` meet after projection by `m`: m·(direction, 0) divided by
// its w, or nothing when w = 0 (the lines stay parallel).
std::optional<glm::dvec2> vanishing_point(const glm::dmat4& m, glm::dvec3 direction);
// How many of the principal axes x, y, z have a vanishing point under m.
int principal_vanishing_points(const glm::dmat4& m);

}  // namespace facet::xform
