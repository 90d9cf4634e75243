// glBegin, glVertex and glEnd: immediate mode's primitives, gathered by the context and drawn at
// glEnd (GL 1.5 §2.6); glRect as the polygon it stands for (§2.10).
#include <GL/gl.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

// glVertex outside glBegin/glEnd is undefined in GL; Facet, like Mesa, ignores it.
void vertex(double x, double y, double z, double w) {
  const glm::vec4 p(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                    static_cast<float>(w));
  entry::command(
      "glVertex",
      [=](Context& c) {
        if (c.inside_begin_end()) c.vertex(p);
      },
      entry::kInside);
}

void rect(double x1, double y1, double x2, double y2) {
  const float a = static_cast<float>(x1), b = static_cast<float>(y1);
  const float cx = static_cast<float>(x2), d = static_cast<float>(y2);
  entry::command("glRect", [=](Context& c) {
    c.begin(GL_POLYGON);
    c.vertex({a, b, 0, 1});
    c.vertex({cx, b, 0, 1});
    c.vertex({cx, d, 0, 1});
    c.vertex({a, d, 0, 1});
    c.end();
  });
}

}  // namespace

extern "C" {

void glBegin(GLenum mode) {
  entry::command("glBegin", [=](Context& c) { c.begin(mode); });
}

void glEnd() {
  entry::command(
      "glEnd",
      [](Context& c) {
        if (!c.inside_begin_end()) return c.error(GL_INVALID_OPERATION, "no glBegin to end");
        c.end();
      },
      entry::kInside);
}

void glVertex2d(GLdouble x, GLdouble y) {
  vertex(x, y, 0, 1);
}
void glVertex2f(GLfloat x, GLfloat y) {
  vertex(x, y, 0, 1);
}
void glVertex2i(GLint x, GLint y) {
  vertex(x, y, 0, 1);
}
void glVertex2s(GLshort x, GLshort y) {
  vertex(x, y, 0, 1);
}
void glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  vertex(x, y, z, 1);
}
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
  vertex(x, y, z, 1);
}
void glVertex3i(GLint x, GLint y, GLint z) {
  vertex(x, y, z, 1);
}
void glVertex3s(GLshort x, GLshort y, GLshort z) {
  vertex(x, y, z, 1);
}
void glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  vertex(x, y, z, w);
}
void glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  vertex(x, y, z, w);
}
void glVertex4i(GLint x, GLint y, GLint z, GLint w) {
  vertex(x, y, z, w);
}
void glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  vertex(x, y, z, w);
}
void glVertex2dv(const GLdouble* v) {
  vertex(v[0], v[1], 0, 1);
}
void glVertex2fv(const GLfloat* v) {
  vertex(v[0], v[1], 0, 1);
}
void glVertex2iv(const GLint* v) {
  vertex(v[0], v[1], 0, 1);
}
void glVertex2sv(const GLshort* v) {
  vertex(v[0], v[1], 0, 1);
}
void glVertex3dv(const GLdouble* v) {
  vertex(v[0], v[1], v[2], 1);
}
void glVertex3fv(const GLfloat* v) {
  vertex(v[0], v[1], v[2], 1);
}
void glVertex3iv(const GLint* v) {
  vertex(v[0], v[1], v[2], 1);
}
void glVertex3sv(const GLshort* v) {
  vertex(v[0], v[1], v[2], 1);
}
void glVertex4dv(const GLdouble* v) {
  vertex(v[0], v[1], v[2], v[3]);
}
void glVertex4fv(const GLfloat* v) {
  vertex(v[0], v[1], v[2], v[3]);
}
void glVertex4iv(const GLint* v) {
  vertex(v[0], v[1], v[2], v[3]);
}
void glVertex4sv(const GLshort* v) {
  vertex(v[0], v[1], v[2], v[3]);
}

void glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
  rect(x1, y1, x2, y2);
}
void glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  rect(x1, y1, x2, y2);
}
void glRecti(GLint x1, GLint y1, GLint x2, GLint y2) {
  rect(x1, y1, x2, y2);
}
void glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) {
  rect(x1, y1, x2, y2);
}
void glRectdv(const GLdouble* a, const GLdouble* b) {
  rect(a[0], a[1], b[0], b[1]);
}
void glRectfv(const GLfloat* a, const GLfloat* b) {
  rect(a[0], a[1], b[0], b[1]);
}
void glRectiv(const GLint* a, const GLint* b) {
  rect(a[0], a[1], b[0], b[1]);
}
void glRectsv(const GLshort* a, const GLshort* b) {
  rect(a[0], a[1], b[0], b[1]);
}

}  // extern "C"
