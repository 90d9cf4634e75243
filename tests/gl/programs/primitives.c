/* The notes' drawing primitives (001, "Drawing Lines" to "Polygons must be convex"): points of
 * several sizes, lines, thick lines, a polyline, a closed loop, glRecti rectangles drawn over
 * each other and a convex polygon, in a 640×480 window with gluOrtho2D(0, 640, 0, 480). */
#include "window.h"

void init(void) {
  glClearColor(1.0, 1.0, 1.0, 0.0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 640.0, 0.0, 480.0);
  glMatrixMode(GL_MODELVIEW);
}

void display(void) {
  int i;
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.0f, 0.0f, 0.0f);
  glPointSize(4.0);
  glBegin(GL_POINTS);
  glVertex2i(100, 50);
  glVertex2i(100, 130);
  glVertex2i(150, 130);
  glEnd();
  glPointSize(1.0);
  glBegin(GL_POINTS);
  for (i = 0; i < 40; ++i) glVertex2i(200 + 3 * i, 40 + (i * 7) % 30);
  glEnd();

  glColor3f(1.0f, 0.0f, 0.0f);
  glBegin(GL_LINES); /* taken in pairs */
  glVertex2i(20, 200);
  glVertex2i(300, 260);
  glVertex2i(20, 230);
  glVertex2i(40, 400);
  glEnd();
  glLineWidth(4.0);
  glColor3f(0.0f, 0.6f, 0.0f);
  glBegin(GL_LINES);
  glVertex2i(60, 420);
  glVertex2i(300, 300);
  glEnd();
  glLineWidth(1.0);

  glColor3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_LINE_STRIP); /* a polyline: a line graph of (x, f(x)) */
  for (i = 0; i <= 60; ++i) glVertex2f(330.0f + 5.0f * i, 300.0f + (float)((i * i) % 97));
  glEnd();
  glBegin(GL_LINE_LOOP);
  glVertex2i(340, 100);
  glVertex2i(420, 120);
  glVertex2i(400, 200);
  glVertex2i(330, 180);
  glEnd();

  glColor3f(0.6f, 0.7f, 0.7f);
  glRecti(460, 40, 600, 140); /* later rectangles are drawn on top of previous ones */
  glColor3f(0.2f, 0.2f, 0.6f);
  glRecti(500, 100, 630, 220);

  glColor3f(1.0f, 0.5f, 0.0f);
  glBegin(GL_POLYGON); /* convex */
  glVertex2i(450, 300);
  glVertex2i(520, 270);
  glVertex2i(600, 310);
  glVertex2i(610, 400);
  glVertex2i(520, 460);
  glVertex2i(440, 390);
  glEnd();
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {640, 480, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
