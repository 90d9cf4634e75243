// User clip planes (GL 1.5 §2.12): glClipPlane fixes a plane in eye coordinates — the plane
// times the inverse of the modelview matrix of the call — and glGetClipPlane reads it back.
// A draw clips to the enabled ones in clip coordinates (render_state: the eye plane times the
// inverse projection), which the pipeline's clipper takes as more planes of the view volume.
#include <GL/gl.h>
#include <glm/matrix.hpp>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glClipPlane(GLenum plane, const GLdouble* equation) {
  const glm::vec4 e(equation[0], equation[1], equation[2], equation[3]);
  entry::command("glClipPlane", [=](Context& c) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + facet::gl::kMaxClipPlanes)
      return c.invalid_enum("plane", plane);
    // In single precision, as Mesa transforms it.
    c.transform.clip_planes[plane - GL_CLIP_PLANE0] = glm::dvec4(e * glm::inverse(c.modelview()));
  });
}

void glGetClipPlane(GLenum plane, GLdouble* equation) {
  entry::immediate("glGetClipPlane", [=](Context& c) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + facet::gl::kMaxClipPlanes)
      return c.invalid_enum("plane", plane);
    const glm::dvec4& p = c.transform.clip_planes[plane - GL_CLIP_PLANE0];
    for (int i = 0; i < 4; ++i) equation[i] = p[i];
  });
}

}  // extern "C"
