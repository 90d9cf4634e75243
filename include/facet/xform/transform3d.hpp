// 3D homogeneous transformations as 4×4 matrices acting on column vectors (x, y, z, 1):
// translation, scaling, rotation about the coordinate axes, shear and reflection.
//
// Angles are in radians; a positive angle turns counter-clockwise when the axis points at the
// viewer (right-hand rule). Rotation about an arbitrary axis is in axis_rotation.hpp.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::xform {

glm::dmat4 translate(glm::dvec3 d);
glm::dmat4 scale(glm::dvec3 s);
glm::dmat4 scale(glm::dvec3 s, glm::dvec3 fixed_point);
glm::dmat4 rotate_x(double radians);
glm::dmat4 rotate_y(double radians);
glm::dmat4 rotate_z(double radians);

// Shears that keep one coordinate's axis plane: shear_z3(a, b) is x' = x + a·z, y' = y + b·z
// (z unchanged); shear_x3(a, b) moves y and z by a·x and b·x; shear_y3(a, b) moves x and z by a·y
// and b·y.
glm::dmat4 shear_x3(double a, double b);
glm::dmat4 shear_y3(double a, double b);
glm::dmat4 shear_z3(double a, double b);

// Reflection through the plane n·p = d (n need not be unit length; it must not be zero):
// the Householder matrix I − 2·n̂n̂ᵀ moved to the plane.
glm::dmat4 reflect_plane(glm::dvec3 normal, double d);
glm::dmat4 reflect_origin3();

// The instance transformation of a symbol: scale it, orient it, then locate it, M = T·R·S.
glm::dmat4 instance_transform(glm::dvec3 size, const glm::dmat3& orientation, glm::dvec3 location);

// Transforms a point (w = 1) and divides by w; a vector (w = 0) is only multiplied.
glm::dvec3 transform_point(const glm::dmat4& m, glm::dvec3 p);
glm::dvec3 transform_vector(const glm::dmat4& m, glm::dvec3 v);

}  // namespace facet::xform
