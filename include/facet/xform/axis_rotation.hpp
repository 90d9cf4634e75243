// Rotation about an arbitrary axis, three ways, so that each derivation can check the others:
// the textbook composition of translations and coordinate-axis rotations, an orthonormal basis
// built with cross products, and Rodrigues' formula.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "facet/core/trace.hpp"

namespace facet::xform {

// The axis through p1 and p2, directed from p1 to p2; they must differ. A positive angle turns
// counter-clockwise seen from p2 looking towards p1.
//
// M = T(p1)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−p1): translate p1 to the origin, turn the axis
// about x into the xz plane (α), about y onto the z axis (β), rotate by θ about z, and undo.
glm::dmat4 rotate_axis_composed(double radians, glm::dvec3 p1, glm::dvec3 p2,
                                Trace* trace = nullptr);

// M = T(p1)·B·Rz(θ)·Bᵀ·T(−p1), with B's columns an orthonormal basis (a, b, u) whose third vector
// is the axis direction u and whose first two come from cross products.
glm::dmat4 rotate_axis_basis(double radians, glm::dvec3 p1, glm::dvec3 p2);

// Rodrigues: R = cos θ·I + sin θ·[u]× + (1 − cos θ)·u·uᵀ for a rotation about the unit vector
// along `axis` (through the origin).
glm::dmat3 rodrigues(double radians, glm::dvec3 axis);

// Rodrigues' rotation about the axis through the origin along `axis`, as a 4×4 matrix.
glm::dmat4 rotate_axis(double radians, glm::dvec3 axis);

}  // namespace facet::xform
