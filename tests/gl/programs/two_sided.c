/* Two-sided lighting (GL_LIGHT_MODEL_TWO_SIDE): an open tube seen from above, whose inside (its
 * back faces) is lit with the back material and the reversed normal; the same tube one-sided;
 * and the polygon modes of the two faces with culling: back faces culled while the fronts are
 * outlined, and front faces culled while the backs are filled. */
#include <math.h>

#include "window.h"

static void tube(void) {
  int i;
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 24; ++i) {
    const float a = 6.2831853f * (float)i / 24.0f, x = cosf(a), z = sinf(a);
    glNormal3f(x, 0, z);
    glVertex3f(x, -1, z);
    glVertex3f(x, 1, z);
  }
  glEnd();
}

static void cell(int k) {
  glViewport((k % 2) * 200, (k / 2) * 200, 200, 200);
}

void init(void) {
  GLfloat red[4] = {0.9f, 0.2f, 0.1f, 1}, blue[4] = {0.1f, 0.3f, 0.9f, 1};
  glClearColor(0.15f, 0.15f, 0.15f, 1);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50, 1, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0, 4, 3, 0, 0, 0, 0, 1, 0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  cell(0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  tube();
  cell(1);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  tube();
  cell(2);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glPolygonMode(GL_FRONT, GL_LINE);
  tube();
  cell(3);
  glCullFace(GL_FRONT);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_FILL);
  glPolygonMode(GL_FRONT, GL_LINE);
  tube();
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {400, 400, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
