/* GLU's quadrics (GLU 1.3 §6): spheres, cylinders, cones, disks and partial disks in every
 * draw style, with smooth, flat and no normals, inside and outside, with texture coordinates,
 * lit; and the error callback for values GLU refuses. */
#include <stdlib.h>

#include "window.h"

#define CELL 64

static GLUquadric* q;
static int errors;

static void GLAPIENTRY on_error(GLenum e) {
  printf("quadric error: %s\n", (const char*)gluErrorString(e));
  ++errors;
}

/* The view of cell (i, j) of a 4 × 4 grid, looking at the origin from a little above. */
static void cell(int i, int j) {
  glViewport(i * CELL, j * CELL, CELL, CELL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40, 1, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0, -3, 4, 0, 0, 0, 0, 0, 1);
}

static void style(GLenum draw, GLenum normals, GLenum orientation, GLboolean texture) {
  gluQuadricDrawStyle(q, draw);
  gluQuadricNormals(q, normals);
  gluQuadricOrientation(q, orientation);
  gluQuadricTexture(q, texture);
}

void init(void) {
  static const GLfloat light[4] = {1, -2, 3, 0}, spec[4] = {0.6f, 0.6f, 0.6f, 1};
  static GLubyte checker[16 * 16 * 3];
  GLuint t;
  int i;
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
  glEnable(GL_COLOR_MATERIAL);
  for (i = 0; i < 16 * 16; ++i) {
    const int on = ((i % 16) / 2 + (i / 16) / 2) % 2;
    checker[3 * i] = (GLubyte)(on ? 240 : 40);
    checker[3 * i + 1] = (GLubyte)(on ? 200 : 60);
    checker[3 * i + 2] = (GLubyte)(on ? 80 : 160);
  }
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  q = gluNewQuadric();
  gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glColor3f(0.8f, 0.5f, 0.3f);

  /* Row 0: spheres — smooth, flat normals under flat shading, textured, inside out. */
  cell(0, 0);
  style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
  gluSphere(q, 1.2, 20, 14);
  cell(1, 0);
  glShadeModel(GL_FLAT);
  style(GLU_FILL, GLU_FLAT, GLU_OUTSIDE, GL_FALSE);
  gluSphere(q, 1.2, 12, 8);
  glShadeModel(GL_SMOOTH);
  cell(2, 0);
  glEnable(GL_TEXTURE_2D);
  glColor3f(1, 1, 1);
  style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_TRUE);
  gluSphere(q, 1.2, 16, 12);
  glDisable(GL_TEXTURE_2D);
  cell(3, 0);
  glColor3f(0.4f, 0.8f, 0.5f);
  glEnable(GL_CULL_FACE); /* the near half culled: the inside of the far half shows */
  style(GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_FALSE);
  gluSphere(q, 1.2, 18, 12);
  glDisable(GL_CULL_FACE);

  /* Row 1: a cylinder, a cone, a textured cylinder inside, a flat-normal cone. */
  cell(0, 1);
  glColor3f(0.3f, 0.5f, 0.9f);
  style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
  glTranslatef(0, 0, -0.8f);
  gluCylinder(q, 0.8, 0.8, 1.6, 16, 3);
  cell(1, 1);
  glTranslatef(0, 0, -0.8f);
  gluCylinder(q, 1.0, 0.0, 1.8, 20, 2);
  cell(2, 1);
  glEnable(GL_TEXTURE_2D);
  glColor3f(1, 1, 1);
  style(GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_TRUE);
  glTranslatef(0, 0, -0.8f);
  gluCylinder(q, 1.0, 0.6, 1.6, 16, 2);
  glDisable(GL_TEXTURE_2D);
  cell(3, 1);
  glColor3f(0.9f, 0.4f, 0.6f);
  glShadeModel(GL_FLAT);
  style(GLU_FILL, GLU_FLAT, GLU_OUTSIDE, GL_FALSE);
  glTranslatef(0, 0, -0.8f);
  gluCylinder(q, 1.0, 0.3, 1.6, 10, 1);
  glShadeModel(GL_SMOOTH);

  /* Row 2: disks — whole, with a hole and textured, partial, partial from the back. */
  cell(0, 2);
  glColor3f(0.9f, 0.8f, 0.3f);
  style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
  gluDisk(q, 0, 1.3, 20, 3);
  cell(1, 2);
  glEnable(GL_TEXTURE_2D);
  glColor3f(1, 1, 1);
  style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_TRUE);
  gluDisk(q, 0.5, 1.3, 24, 2);
  glDisable(GL_TEXTURE_2D);
  cell(2, 2);
  glColor3f(0.5f, 0.9f, 0.9f);
  style(GLU_FILL, GLU_NONE, GLU_OUTSIDE, GL_FALSE);
  glNormal3f(0, 0, 1);
  gluPartialDisk(q, 0.3, 1.3, 16, 3, 30, 240);
  cell(3, 2);
  style(GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_FALSE);
  gluPartialDisk(q, 0, 1.3, 16, 2, 200, -120);

  /* Row 3: lines, silhouettes and points, unlit. */
  glDisable(GL_LIGHTING);
  glColor3f(1, 1, 1);
  cell(0, 3);
  style(GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
  gluSphere(q, 1.2, 12, 8);
  cell(1, 3);
  style(GLU_SILHOUETTE, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
  glTranslatef(0, 0, -0.8f);
  gluCylinder(q, 1.0, 0.5, 1.6, 12, 3);
  glTranslatef(0, 0, 0.8f);
  gluPartialDisk(q, 0.2, 0.6, 10, 2, 0, 270);
  cell(2, 3);
  style(GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
  gluPartialDisk(q, 0.4, 1.3, 12, 3, 45, 270);
  glTranslatef(0, 0, -0.8f);
  gluCylinder(q, 0.3, 0.3, 1.6, 8, 4);
  cell(3, 3);
  glPointSize(2);
  style(GLU_POINT, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
  gluSphere(q, 1.2, 14, 9);
  gluDisk(q, 1.4, 1.6, 20, 1);
  glPointSize(1);

  /* Errors: each reported through the callback, nothing drawn. */
  gluSphere(q, -1, 8, 8);
  gluCylinder(q, 1, 1, 1, 1, 1);
  gluDisk(q, 2, 1, 8, 1);
  gluQuadricDrawStyle(q, GL_TRIANGLES);
  printf("%d errors, GL error 0x%04x\n", errors, glGetError());
  gluDeleteQuadric(q);
}

int main(int argc, char** argv) {
  struct window w = {4 * CELL, 4 * CELL, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
