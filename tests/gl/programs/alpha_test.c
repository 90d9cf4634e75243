/* The alpha test (GL 1.5 §4.1.4): rows of quads whose alpha runs from 0 at the left to 1 at the
 * right, each drawn under one comparison against 0.5 (GL_NEVER … GL_ALWAYS), so that the test
 * cuts each row where the alpha crosses the reference; the test with fog, and its state. */
#include "window.h"

static void gradient(float y) {
  glBegin(GL_QUADS);
  glColor4f(0.9f, 0.3f, 0.1f, 0.0f);
  glVertex2f(10, y);
  glColor4f(0.1f, 0.4f, 0.9f, 1.0f);
  glVertex2f(290, y);
  glVertex2f(290, y + 20);
  glColor4f(0.9f, 0.3f, 0.1f, 0.0f);
  glVertex2f(10, y + 20);
  glEnd();
}

void init(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, 300, 0, 250);
  glMatrixMode(GL_MODELVIEW);
}

void display(void) {
  const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                           GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  GLfloat ref;
  GLint func;
  int i;
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_ALPHA_TEST);
  for (i = 0; i < 8; ++i) {
    glAlphaFunc(funcs[i], 0.5f);
    gradient(5.0f + 25.0f * (float)i);
  }
  glAlphaFunc(GL_GEQUAL, 0.25f);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 2);
  gradient(210);
  glGetFloatv(GL_ALPHA_TEST_REF, &ref);
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &func);
  printf("alpha test: %d, func 0x%x, ref %.3g\n", glIsEnabled(GL_ALPHA_TEST), func, ref);
  glAlphaFunc(GL_RED, 0.5f);
  print_errors("glAlphaFunc(bad)");
  glAlphaFunc(GL_LESS, 2.0f); /* clamped to 1 */
  glGetFloatv(GL_ALPHA_TEST_REF, &ref);
  printf("clamped ref %.3g\n", ref);
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {300, 250, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
