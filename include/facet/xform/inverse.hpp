// Matrix inverses: the general inverse by cofactors (adjugate over determinant), and the fast
// inverses of affine and rigid transformations. The closed forms of the elementary transforms
// are the transforms with negated parameters: T(d)⁻¹ = T(−d), R(θ)⁻¹ = R(−θ) = R(θ)ᵀ,
// S(s)⁻¹ = S(1/s), shear(a)⁻¹ = shear(−a).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace facet::xform {

// Cofactor expansion along the first row.
double determinant(const glm::dmat3& m) noexcept;
double determinant(const glm::dmat4& m) noexcept;

// Throws kInvalidArgument ("matrix is singular, determinant = …") when |det| is below 1e-12
// of the scale of the matrix (its largest element to the power n).
glm::dmat3 inverse_by_cofactors(const glm::dmat3& m);
glm::dmat4 inverse_by_cofactors(const glm::dmat4& m);

// For M = [A t; 0 1]: M⁻¹ = [A⁻¹ −A⁻¹t; 0 1]. Throws if the last row is not (0, 0, 0, 1) or A is
// singular.
glm::dmat4 affine_inverse(const glm::dmat4& m);

// For a rotation plus translation M = [R t; 0 1]: M⁻¹ = [Rᵀ −Rᵀt; 0 1]. Assumes R orthonormal.
glm::dmat4 rigid_inverse(const glm::dmat4& m) noexcept;

}  // namespace facet::xform
