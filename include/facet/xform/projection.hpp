// Projection matrices from eye coordinates to clip coordinates, with OpenGL's conventions:
// the view volume maps to the cube [−1, 1]³, near to z = −1 and far to z = +1.
#pragma once

#include <glm/mat4x4.hpp>

namespace facet::xform {

// glOrtho. Throws when left = right, bottom = top or near = far.
glm::dmat4 ortho(double left, double right, double bottom, double top, double near, double far);

// glFrustum (may be asymmetric). Throws unless 0 < near < far, left ≠ right, bottom ≠ top.
glm::dmat4 frustum(double left, double right, double bottom, double top, double near, double far);

// gluPerspective with fovy in radians, in (0, π). Throws for aspect ≤ 0 or a bad near/far.
glm::dmat4 perspective(double fovy, double aspect, double near, double far);

// The simple perspective of the texts: centre of projection at the origin, projection plane
// z = d (d ≠ 0): (x, y, z) ↦ (x, y, z, z/d), which divides to (d·x/z, d·y/z, d).
glm::dmat4 simple_perspective(double d);

// View normalization of a frustum in three steps, with perspective·scale·shear = frustum(...):
// shear H turns the frustum into a right pyramid, S scales its sides to 45°, and N maps the
// pyramid to the canonical cube keeping the order of depths.
struct ViewNormalization {
  glm::dmat4 shear, scale, perspective;
};
ViewNormalization normalize_frustum(double left, double right, double bottom, double top,
                                    double near, double far);

}  // namespace facet::xform
