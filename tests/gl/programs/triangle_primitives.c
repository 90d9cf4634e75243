/* Every filled primitive of glBegin — triangles, strips, fans, quads, quad strips, polygons — in
 * smooth and flat shading (the provoking vertex of each), in the polygon modes GL_LINE and
 * GL_POINT for one face or both, with back faces culled in one column and clockwise fronts. */
#include <math.h>

#include "window.h"

static void fan_of(GLenum mode, float cx, float cy, float r, int n) {
  int i;
  glBegin(mode);
  if (mode == GL_TRIANGLE_FAN) {
    glColor3f(1, 1, 1);
    glVertex2f(cx, cy);
  }
  for (i = 0; i <= n; ++i) {
    float a = 6.2831853f * (float)i / (float)n;
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)(i % 3) / 2.0f);
    glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
  }
  glEnd();
}

static void row(float y) {
  int i;
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(10, y);
  glColor3f(0, 1, 0); glVertex2f(70, y + 10);
  glColor3f(0, 0, 1); glVertex2f(30, y + 60);
  glColor3f(1, 1, 0); glVertex2f(40, y + 5);   /* clockwise */
  glColor3f(0, 1, 1); glVertex2f(75, y + 65);
  glColor3f(1, 0, 1); glVertex2f(90, y + 2);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i < 8; ++i) {
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1));
    glVertex2f(100.0f + 12.0f * (float)i, y + ((i & 1) ? 60.0f : 5.0f));
  }
  glEnd();
  fan_of(GL_TRIANGLE_FAN, 230, y + 32, 30, 7);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0); glVertex2f(270, y + 5);
  glColor3f(0, 1, 0); glVertex2f(320, y + 10);
  glColor3f(0, 0, 1); glVertex2f(325, y + 60);
  glColor3f(1, 1, 1); glVertex2f(275, y + 55);
  glEnd();
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i < 6; ++i) {
    glColor3f((float)i / 5.0f, 1.0f - (float)i / 5.0f, 0.5f);
    glVertex2f(335.0f + 14.0f * (float)i, y + 5.0f + (float)(i % 2) * 6.0f);
    glColor3f(0.2f, (float)i / 5.0f, 1.0f);
    glVertex2f(335.0f + 14.0f * (float)i, y + 60.0f - (float)(i % 2) * 6.0f);
  }
  glEnd();
  fan_of(GL_POLYGON, 450, y + 32, 28, 9);
}

void init(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 500, 0, 420, -1, 1);
  glMatrixMode(GL_MODELVIEW);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  row(5);
  glShadeModel(GL_FLAT);
  row(75);
  glShadeModel(GL_SMOOTH);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  row(145);
  glPolygonMode(GL_FRONT, GL_POINT);
  glPolygonMode(GL_BACK, GL_FILL);
  glPointSize(3);
  row(215);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_CULL_FACE);
  row(285);
  glFrontFace(GL_CW);
  row(350);
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {500, 420, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
