// 2D homogeneous transformations as 3×3 matrices acting on column vectors (x, y, 1):
// translation, scaling, rotation, shear and reflection, about the origin or a given point.
//
// Angles are in radians, counter-clockwise positive. A transform "about" a point p is the
// composition T(p)·M·T(−p): move p to the origin, apply M, move back.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

namespace facet::xform {

glm::dmat3 translate(glm::dvec2 d);
glm::dmat3 scale(glm::dvec2 s);
glm::dmat3 scale(glm::dvec2 s, glm::dvec2 fixed_point);
glm::dmat3 rotate(double radians);
glm::dmat3 rotate(double radians, glm::dvec2 pivot);

// x-shear x' = x + a·(y − y_ref); y-shear y' = y + b·(x − x_ref). The reference line (y = y_ref or
// x = x_ref) is left fixed.
glm::dmat3 shear_x(double a, double y_ref = 0);
glm::dmat3 shear_y(double b, double x_ref = 0);

// Reflections: about the x axis (y → −y), the y axis, the origin, the lines y = x and y = −x,
// and any line y = m·x + b.
glm::dmat3 reflect_x_axis();
glm::dmat3 reflect_y_axis();
glm::dmat3 reflect_origin();
glm::dmat3 reflect_y_equals_x();
glm::dmat3 reflect_y_equals_minus_x();
glm::dmat3 reflect_line(double m, double b);

// Applies a homogeneous 2D transform to a point (w = 1) and divides by the resulting w.
glm::dvec2 transform_point(const glm::dmat3& m, glm::dvec2 p);

}  // namespace facet::xform
