/* The texts' "simple.c" as it used to be (000, "It used to be easy"): a white square from
 * glBegin(GL_QUADS) on GLUT's default 300×300 window, every other state at its default. */
#include "window.h"

void mydisplay(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_QUADS);
  glVertex2f(-0.5, -0.5);
  glVertex2f(-0.5, 0.5);
  glVertex2f(0.5, 0.5);
  glVertex2f(0.5, -0.5);
  glEnd();
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {300, 300, 0, 0, 0};
  return run_window(argc, argv, w, NULL, mydisplay);
}
