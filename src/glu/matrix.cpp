// GLU's matrix helpers (GLU 1.3 §4): gluOrtho2D, gluPerspective, gluLookAt, gluPickMatrix, and
// the mappings between object and window coordinates, gluProject and gluUnProject(4). They
// build their matrices as the SGI sample implementation does (gluLookAt in single precision,
// the rest in double) and hand them to the current context through GL's own calls.
#include <GL/glu.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <numbers>

namespace {

glm::dmat4 from_array(const GLdouble* m) {
  return glm::make_mat4(m);
}

}  // namespace

extern "C" {

void gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  glOrtho(left, right, bottom, top, -1, 1);
}

void gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble near_val, GLdouble far_val) {
  const double radians = fovy / 2 * std::numbers::pi / 180;
  const double depth = far_val - near_val;
  const double sine = std::sin(radians);
  // A degenerate frustum changes nothing.
  if (depth == 0 || sine == 0 || aspect == 0) return;
  const double cotangent = std::cos(radians) / sine;
  glm::dmat4 m(1.0);
  m[0][0] = cotangent / aspect;
  m[1][1] = cotangent;
  m[2][2] = -(far_val + near_val) / depth;
  m[2][3] = -1;
  m[3][2] = -2 * near_val * far_val / depth;
  m[3][3] = 0;
  glMultMatrixd(glm::value_ptr(m));
}

void gluLookAt(GLdouble eye_x, GLdouble eye_y, GLdouble eye_z, GLdouble center_x, GLdouble center_y,
               GLdouble center_z, GLdouble up_x, GLdouble up_y, GLdouble up_z) {
  // The camera's axes: forward towards the centre, side = forward × up, up = side × forward.
  auto unit = [](glm::vec3 v) {
    const float length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return length == 0 ? v : v / length;
  };
  const glm::vec3 forward =
      unit({static_cast<float>(center_x - eye_x), static_cast<float>(center_y - eye_y),
            static_cast<float>(center_z - eye_z)});
  const glm::vec3 up0(static_cast<float>(up_x), static_cast<float>(up_y), static_cast<float>(up_z));
  const glm::vec3 side = unit(glm::cross(forward, up0));
  const glm::vec3 up = glm::cross(side, forward);
  glm::mat4 m(1.0f);  // rows side, up, −forward
  for (int i = 0; i < 3; ++i) {
    m[i][0] = side[i];
    m[i][1] = up[i];
    m[i][2] = -forward[i];
  }
  glMultMatrixf(glm::value_ptr(m));
  glTranslated(-eye_x, -eye_y, -eye_z);
}

void gluPickMatrix(GLdouble x, GLdouble y, GLdouble width, GLdouble height, GLint* viewport) {
  if (width <= 0 || height <= 0) return;
  // The picking region scaled up to fill the viewport.
  glTranslatef(static_cast<GLfloat>((viewport[2] - 2 * (x - viewport[0])) / width),
               static_cast<GLfloat>((viewport[3] - 2 * (y - viewport[1])) / height), 0);
  glScalef(static_cast<GLfloat>(viewport[2] / width), static_cast<GLfloat>(viewport[3] / height),
           1);
}

GLint gluProject(GLdouble obj_x, GLdouble obj_y, GLdouble obj_z, const GLdouble* model,
                 const GLdouble* proj, const GLint* view, GLdouble* win_x, GLdouble* win_y,
                 GLdouble* win_z) {
  glm::dvec4 v = from_array(proj) * (from_array(model) * glm::dvec4(obj_x, obj_y, obj_z, 1));
  if (v.w == 0) return GL_FALSE;
  v /= v.w;
  // Normalized device coordinates to the viewport, depth to [0, 1].
  *win_x = view[0] + (1 + v.x) * view[2] / 2;
  *win_y = view[1] + (1 + v.y) * view[3] / 2;
  *win_z = (1 + v.z) / 2;
  return GL_TRUE;
}

GLint gluUnProject4(GLdouble win_x, GLdouble win_y, GLdouble win_z, GLdouble clip_w,
                    const GLdouble* model, const GLdouble* proj, const GLint* view,
                    GLdouble near_val, GLdouble far_val, GLdouble* obj_x, GLdouble* obj_y,
                    GLdouble* obj_z, GLdouble* obj_w) {
  const glm::dmat4 pm = from_array(proj) * from_array(model);
  if (glm::determinant(pm) == 0) return GL_FALSE;
  const glm::dvec4 in((win_x - view[0]) * 2 / view[2] - 1, (win_y - view[1]) * 2 / view[3] - 1,
                      (win_z - near_val) / (far_val - near_val) * 2 - 1, clip_w);
  const glm::dvec4 out = glm::inverse(pm) * in;
  if (out.w == 0) return GL_FALSE;
  *obj_x = out.x;
  *obj_y = out.y;
  *obj_z = out.z;
  *obj_w = out.w;
  return GL_TRUE;
}

GLint gluUnProject(GLdouble win_x, GLdouble win_y, GLdouble win_z, const GLdouble* model,
                   const GLdouble* proj, const GLint* view, GLdouble* obj_x, GLdouble* obj_y,
                   GLdouble* obj_z) {
  GLdouble w = 0;
  if (!gluUnProject4(win_x, win_y, win_z, 1, model, proj, view, 0, 1, obj_x, obj_y, obj_z, &w))
    return GL_FALSE;
  *obj_x /= w;
  *obj_y /= w;
  *obj_z /= w;
  return GL_TRUE;
}

}  // extern "C"
