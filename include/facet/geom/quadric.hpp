// The general quadric surface of the texts: the points p where
//
//   F(p) = pᵀ A p + bᵀ p + c = 0,
//
// A symmetric 3×3, b a vector, c a scalar — ten independent coefficients. Ellipsoids, cylinders,
// cones, paraboloids and hyperboloids are groups of them; an affine map M takes the quadric to
// another (in homogeneous form Q = [A b/2; bᵀ/2 c], the image is M⁻ᵀ Q M⁻¹). A ray p0 + t·d meets
// it where the scalar quadratic
//
//   (dᵀAd) t² + (2 p0ᵀAd + bᵀd) t + F(p0) = 0
//
// holds; the normal is the gradient ∇F = 2Ap + b, pointing to where F > 0 (outside, for the
// factory shapes).
#pragma once

#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace facet::geom {

struct Quadric {
  glm::dmat3 a{0};  // symmetric
  glm::dvec3 b{0};
  double c = 0;

  // From the ten coefficients of A x² + B y² + C z² + D xy + E yz + F xz + G x + H y + I z + J.
  static Quadric from_coefficients(double A, double B, double C, double D, double E, double F,
                                   double G, double H, double I, double J);
  double value(glm::dvec3 p) const;                      // F(p)
  glm::dvec3 gradient(glm::dvec3 p) const;               // ∇F(p), not normalized
  glm::dmat4 homogeneous() const;                        // Q, so F(p) = (p, 1)ᵀ Q (p, 1)
  static Quadric from_homogeneous(const glm::dmat4& q);  // symmetrized
};

// Shapes about the origin, F < 0 inside: the ellipsoid with semi-axes r, the infinite cylinder
// x² + y² = r² along z, the double cone x² + y² = z² tan²(half angle), the paraboloid z = x² + y²
// (F = x² + y² − z), the hyperboloid of one sheet x² + y² − z² = 1.
Quadric ellipsoid(glm::dvec3 radii);
Quadric cylinder_z(double radius);
Quadric cone_z(double half_angle_radians);
Quadric paraboloid_z();
Quadric hyperboloid_z();

// The quadric of the surface moved by the affine map m (m invertible; throws kInvalidArgument
// otherwise).
Quadric transformed(const Quadric& q, const glm::dmat4& m);

struct QuadricHit {
  double t = 0;
  glm::dvec3 point{0};
  glm::dvec3 normal{0};  // unit gradient
};

// Every parameter t where p0 + t·d meets the surface, ascending (none, one or two; a ray inside
// the surface — F identically 0 along it — gives none); the linear case (dᵀAd = 0) included.
std::vector<double> intersect_parameters(const Quadric& q, glm::dvec3 p0, glm::dvec3 d);
// The first hit with t > t_min, if any.
std::optional<QuadricHit> intersect(const Quadric& q, glm::dvec3 p0, glm::dvec3 d,
                                    double t_min = 1e-9);

}  // namespace facet::geom
