/* GL 1.4's point parameters (GL 1.5 §3.3): points whose size the distance attenuation derives
 * from their eye distance, d, as size / √(a + b·d + c·d²), clamped to GL_POINT_SIZE_MIN and
 * GL_POINT_SIZE_MAX — a row of points going away from the eye under three attenuations, the
 * size range alone, points of polygons in point mode — and the parameters read back. */
#define GL_GLEXT_PROTOTYPES
#include "window.h"

static void row(float y) {
  int i;
  glBegin(GL_POINTS);
  for (i = 0; i < 8; ++i) glVertex3f(-3.5f + (float)i, y, -2.0f - 2.5f * (float)i);
  glEnd();
}

void display(void) {
  static const GLfloat quadratic[3] = {0, 0, 0.02f}, linear[3] = {0.2f, 0.1f, 0},
                       constant[3] = {1, 0, 0};
  GLfloat v[3];
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50, 2, 1, 40);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glPointSize(24);

  glColor3f(1, 0.3f, 0.3f);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  row(2.4f);
  glColor3f(0.3f, 1, 0.3f);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, linear);
  glPointParameterf(GL_POINT_SIZE_MIN, 4);
  glPointParameterf(GL_POINT_SIZE_MAX, 14);
  row(0.8f);
  /* The range alone clamps the size. */
  glColor3f(0.3f, 0.5f, 1);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, constant);
  row(-0.8f);
  /* A quad's corners in point mode, attenuated. */
  glColor3f(1, 1, 0.3f);
  glPointParameterf(GL_POINT_SIZE_MIN, 0);
  glPointParameterf(GL_POINT_SIZE_MAX, 64);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glBegin(GL_QUADS);
  glVertex3f(-3, -1.6f, -4);
  glVertex3f(3, -1.6f, -4);
  glVertex3f(3, -3, -10);
  glVertex3f(-3, -3, -10);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
  printf("attenuation %g %g %g\n", v[0], v[1], v[2]);
  glGetFloatv(GL_POINT_SIZE_MIN, v);
  printf("size min %g\n", v[0]);
  glGetFloatv(GL_POINT_SIZE_MAX, v);
  printf("size max %g\n", v[0]);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -1);
  print_errors("a negative fade threshold");
  glPointParameterf(GL_POINT_SIZE_MIN, -1);
  print_errors("a negative size");
}

int main(int argc, char** argv) {
  struct window w = {256, 128, 0, 0, 0};
  return run_window(argc, argv, w, NULL, display);
}
