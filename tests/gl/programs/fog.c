/* Fog (GL 1.5 §3.10): rows of quads going away from the eye under linear, exp and exp² fog,
 * fog with lighting, fog coordinates given per vertex (GL_FOG_COORD), and the fog state read
 * back with its errors. */
#define GL_GLEXT_PROTOTYPES /* gl.h then declares glFogCoordf */
#include "window.h"

static void floor_strip(float x) {
  int i;
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 20; ++i) {
    const float z = -2.0f - (float)i;
    glColor3f(0.9f, 0.5f * (float)(i % 2), 0.2f);
    glNormal3f(0, 1, 0);
    glVertex3f(x, -1, z);
    glVertex3f(x + 1.2f, -1, z);
  }
  glEnd();
}

void init(void) {
  GLfloat grey[4] = {0.5f, 0.5f, 0.55f, 1};
  glClearColor(0.5f, 0.5f, 0.55f, 1);
  glEnable(GL_DEPTH_TEST);
  glFogfv(GL_FOG_COLOR, grey);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.6, 0.6, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void display(void) {
  GLfloat v[4];
  GLint mode;
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 3);
  glFogf(GL_FOG_END, 15);
  floor_strip(-3.0f);
  glFogi(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 0.15f);
  floor_strip(-1.6f);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.12f);
  floor_strip(-0.2f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  floor_strip(1.2f);
  glDisable(GL_LIGHTING);
  /* Fog coordinates from the vertices: dense at the left, clear at the right. */
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 10);
  glBegin(GL_QUADS);
  for (i = 0; i < 4; ++i) {
    glColor3f(0.1f, 0.3f + 0.15f * (float)i, 0.9f);
    glFogCoordf(10.0f - 3.0f * (float)i);
    glVertex3f(-2.5f + 1.2f * (float)i, 0.6f, -4);
    glVertex3f(-1.5f + 1.2f * (float)i, 0.6f, -4);
    glFogCoordf(3.0f * (float)i);
    glVertex3f(-1.5f + 1.2f * (float)i, 1.6f, -4);
    glVertex3f(-2.5f + 1.2f * (float)i, 1.6f, -4);
  }
  glEnd();
  glGetFloatv(GL_FOG_COLOR, v);
  glGetIntegerv(GL_FOG_MODE, &mode);
  printf("fog colour %.3g %.3g %.3g %.3g, mode 0x%x, enabled %d\n", v[0], v[1], v[2], v[3], mode,
         glIsEnabled(GL_FOG));
  glGetFloatv(GL_FOG_END, v);
  printf("fog end %.3g\n", v[0]);
  glFogi(GL_FOG_MODE, GL_LINE);
  glFogf(GL_FOG_DENSITY, -1);
  glFogf(GL_FOG_COLOR, 1);
  glFogi(GL_FOG_COORD_SRC, GL_RED);
  print_errors("bad fog");
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {400, 240, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
