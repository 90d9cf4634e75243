// The matrix stacks and the commands that change the current matrix (GL 1.5 §2.11.2): modes,
// loads and products, push and pop, rotation, translation, scale, glFrustum and glOrtho. Each
// builds its matrix in single precision from the arguments rounded to float, as Mesa does, so
// that both give the same vertices.
#include <array>
#include <cmath>
#include <numbers>

#include <GL/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

glm::mat4 from_array(const float* m) {
  glm::mat4 r;
  for (int i = 0; i < 16; ++i) r[i / 4][i % 4] = m[i];
  return r;
}
glm::mat4 from_array(const double* m) {
  glm::mat4 r;
  for (int i = 0; i < 16; ++i) r[i / 4][i % 4] = static_cast<float>(m[i]);
  return r;
}

void load(const glm::mat4& m) {
  entry::command("glLoadMatrix", [=](Context& c) { c.matrix() = m; });
}
void multiply(const glm::mat4& m) {
  entry::command("glMultMatrix", [=](Context& c) { c.multiply_matrix(m); });
}

// The rotation by `degrees` about (x, y, z) of GL 1.5 §2.11.2, rounded as Mesa rounds it: the
// angle in radians rounded to float, its sine and cosine in float, the products of the unit
// axis's coordinates formed first. A
// rotation about a coordinate axis is built exactly (no round-off from normalizing the axis),
// and an axis too short to normalize gives no rotation.
glm::mat4 rotation(float degrees, float x, float y, float z) {
  const auto radians = static_cast<float>(static_cast<double>(degrees) * std::numbers::pi / 180.0);
  float s = std::sin(radians);
  const float c = std::cos(radians);
  glm::mat4 m(1.0f);  // m[column][row]
  if (x == 0 && y == 0 && z != 0) {
    if (z < 0) s = -s;
    m[0][0] = c, m[1][1] = c, m[1][0] = -s, m[0][1] = s;
    return m;
  }
  if (x == 0 && z == 0 && y != 0) {
    if (y < 0) s = -s;
    m[0][0] = c, m[2][2] = c, m[2][0] = s, m[0][2] = -s;
    return m;
  }
  if (y == 0 && z == 0 && x != 0) {
    if (x < 0) s = -s;
    m[1][1] = c, m[2][2] = c, m[2][1] = -s, m[1][2] = s;
    return m;
  }
  const float length = std::sqrt(x * x + y * y + z * z);
  if (length <= 1.0e-4f) return m;
  x /= length, y /= length, z /= length;
  const float xx = x * x, yy = y * y, zz = z * z;
  const float xy = x * y, yz = y * z, zx = z * x;
  const float xs = x * s, ys = y * s, zs = z * s;
  const float k = 1 - c;
  m[0][0] = k * xx + c, m[1][0] = k * xy - zs, m[2][0] = k * zx + ys;
  m[0][1] = k * xy + zs, m[1][1] = k * yy + c, m[2][1] = k * yz - xs;
  m[0][2] = k * zx - ys, m[1][2] = k * yz + xs, m[2][2] = k * zz + c;
  return m;
}

void rotate(double degrees, double x, double y, double z) {
  const glm::mat4 m = rotation(static_cast<float>(degrees), static_cast<float>(x),
                               static_cast<float>(y), static_cast<float>(z));
  entry::command("glRotate", [=](Context& c) { c.multiply_matrix(m); });
}

void translate(double x, double y, double z) {
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 1);
  entry::command("glTranslate", [=](Context& c) { c.multiply_matrix(m); });
}

void scale(double x, double y, double z) {
  glm::mat4 m(1.0f);
  m[0][0] = static_cast<float>(x), m[1][1] = static_cast<float>(y), m[2][2] = static_cast<float>(z);
  entry::command("glScale", [=](Context& c) { c.multiply_matrix(m); });
}

// glFrustum's and glOrtho's planes, rounded to float as Mesa rounds them before building the
// matrix.
std::array<float, 6> planes(double l, double r, double b, double t, double n, double f) {
  return {static_cast<float>(l), static_cast<float>(r), static_cast<float>(b),
          static_cast<float>(t), static_cast<float>(n), static_cast<float>(f)};
}

}  // namespace

extern "C" {

void glMatrixMode(GLenum mode) {
  entry::command("glMatrixMode", [=](Context& c) {
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE && mode != GL_COLOR)
      return c.invalid_enum("mode", mode);
    c.transform.matrix_mode = mode;
  });
}

void glLoadIdentity() {
  entry::command("glLoadIdentity", [](Context& c) { c.matrix() = glm::mat4(1.0f); });
}

void glLoadMatrixf(const GLfloat* m) {
  load(from_array(m));
}
void glLoadMatrixd(const GLdouble* m) {
  load(from_array(m));
}
void glMultMatrixf(const GLfloat* m) {
  multiply(from_array(m));
}
void glMultMatrixd(const GLdouble* m) {
  multiply(from_array(m));
}
void glLoadTransposeMatrixf(const GLfloat* m) {
  load(glm::transpose(from_array(m)));
}
void glLoadTransposeMatrixd(const GLdouble* m) {
  load(glm::transpose(from_array(m)));
}
void glMultTransposeMatrixf(const GLfloat* m) {
  multiply(glm::transpose(from_array(m)));
}
void glMultTransposeMatrixd(const GLdouble* m) {
  multiply(glm::transpose(from_array(m)));
}

void glPushMatrix() {
  entry::command("glPushMatrix", [](Context& c) {
    if (!c.matrix_stack().push()) c.error(GL_STACK_OVERFLOW, "the matrix stack is full");
  });
}

void glPopMatrix() {
  entry::command("glPopMatrix", [](Context& c) {
    if (!c.matrix_stack().pop()) c.error(GL_STACK_UNDERFLOW, "the matrix stack has one matrix");
  });
}

void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  rotate(angle, x, y, z);
}
void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  rotate(angle, x, y, z);
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  translate(x, y, z);
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  translate(x, y, z);
}
void glScalef(GLfloat x, GLfloat y, GLfloat z) {
  scale(x, y, z);
}
void glScaled(GLdouble x, GLdouble y, GLdouble z) {
  scale(x, y, z);
}

void glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val,
               GLdouble far_val) {
  const auto [l, r, b, t, n, f] = planes(left, right, bottom, top, near_val, far_val);
  entry::command("glFrustum", [=](Context& c) {
    if (n <= 0 || f <= 0 || l == r || b == t || n == f)
      return c.error(GL_INVALID_VALUE,
                     "needs near, far > 0, near ≠ far, left ≠ right, bottom ≠ top");
    glm::mat4 m(0.0f);
    m[0][0] = 2 * n / (r - l);
    m[1][1] = 2 * n / (t - b);
    m[2][0] = (r + l) / (r - l);
    m[2][1] = (t + b) / (t - b);
    m[2][2] = -(f + n) / (f - n);
    m[2][3] = -1;
    m[3][2] = -(2 * f * n) / (f - n);
    c.multiply_matrix(m);
  });
}

void glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val,
             GLdouble far_val) {
  const auto [l, r, b, t, n, f] = planes(left, right, bottom, top, near_val, far_val);
  entry::command("glOrtho", [=](Context& c) {
    if (l == r || b == t || n == f)
      return c.error(GL_INVALID_VALUE, "needs left ≠ right, bottom ≠ top, near ≠ far");
    glm::mat4 m(1.0f);
    m[0][0] = 2 / (r - l);
    m[1][1] = 2 / (t - b);
    m[2][2] = -2 / (f - n);
    m[3][0] = -(r + l) / (r - l);
    m[3][1] = -(t + b) / (t - b);
    m[3][2] = -(f + n) / (f - n);
    c.multiply_matrix(m);
  });
}

void glActiveTexture(GLenum texture) {
  entry::command("glActiveTexture", [=](Context& c) {
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + facet::gl::kMaxTextureUnits)
      return c.invalid_enum("texture unit", texture);
    c.texture.active = texture;
  });
}

}  // extern "C"
