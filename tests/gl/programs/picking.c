/* Selection and picking (GL 1.5 §5.2, as the red book's select.c and picksquare.c use it):
 * named triangles and quads at several depths, drawn in GL_SELECT mode — first the whole view,
 * then a pick region from gluPickMatrix — and their hit records printed (names, depth range);
 * nested names, a primitive cut by the near plane, a clip plane, a raster position (a hit)
 * and a bitmap (none: GL 1.5 appendix B, corollary 6); the errors; then the scene drawn
 * normally. */
#include "window.h"

#define SIZE 128

static GLuint buffer[256];

static void print_hits(const char* what, GLint hits) {
  GLuint* p = buffer;
  GLint i;
  GLuint j;
  printf("%s: %d hits\n", what, hits);
  for (i = 0; i < hits; ++i) {
    const GLuint names = *p++;
    const double z0 = (double)*p++ / 4294967295.0, z1 = (double)*p++ / 4294967295.0;
    printf("  %u names, z %.3f to %.3f:", names, z0, z1);
    for (j = 0; j < names; ++j) printf(" %u", *p++);
    printf("\n");
  }
}

static void triangle(float x, float y, float z) {
  glBegin(GL_TRIANGLES);
  glVertex3f(x, y, z);
  glVertex3f(x + 1.5f, y, z - 0.5f);
  glVertex3f(x + 0.75f, y + 1.5f, z);
  glEnd();
}

static void scene(void) {
  glLoadName(1);
  glColor3f(1, 0.3f, 0.2f);
  triangle(-2, -2, -3);
  glLoadName(2);
  glColor3f(0.2f, 1, 0.3f);
  triangle(-0.5f, -0.5f, -5);
  glPushName(20); /* nested: 2, 20 */
  glColor3f(0.2f, 0.3f, 1);
  triangle(0.5f, 0.5f, -4);
  glPopName();
  glLoadName(3); /* crosses the near plane: its hit starts at depth 0 */
  glColor3f(1, 1, 0.2f);
  glBegin(GL_QUADS);
  glVertex3f(-2, 1, 0);
  glVertex3f(-1, 1, 0);
  glVertex3f(-1, 1.5f, -8);
  glVertex3f(-2, 1.5f, -8);
  glEnd();
  glLoadName(4); /* outside the view volume: no hit */
  triangle(20, 0, -5);
  glLoadName(5); /* lines and points */
  glBegin(GL_LINES);
  glVertex3f(1.5f, -2, -6);
  glVertex3f(2, -1, -7);
  glEnd();
  glBegin(GL_POINTS);
  glVertex3f(-1.5f, 0, -9);
  glEnd();
}

void init(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glEnable(GL_DEPTH_TEST);
}

static void projection(int pick, double x, double y) {
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (pick) gluPickMatrix(x, y, 5, 5, viewport);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void display(void) {
  static const GLubyte dot[1] = {0x80};
  static const GLdouble plane[4] = {1, 0, 0, 0.2};
  GLint v[3];
  glSelectBuffer(256, buffer);
  glRenderMode(GL_SELECT);
  glGetIntegerv(GL_RENDER_MODE, v);
  printf("render mode 0x%04x\n", v[0]);
  glInitNames();
  glPushName(0);
  projection(0, 0, 0);
  scene();
  print_hits("everything", glRenderMode(GL_RENDER));

  /* Picking at the green triangle's corner, then at empty space. */
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  projection(1, 64 + 6, 64 + 6);
  scene();
  print_hits("pick at (70, 70)", glRenderMode(GL_RENDER));
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  projection(1, 120, 8);
  scene();
  print_hits("pick at (120, 8)", glRenderMode(GL_RENDER));

  /* A clip plane removes the left half; a raster position and a bitmap are hits. */
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  projection(0, 0, 0);
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  scene();
  glDisable(GL_CLIP_PLANE0);
  glLoadName(6);
  glRasterPos3f(0, 0, -2);
  glLoadName(7);
  glBitmap(1, 1, 0, 0, 0, 0, dot);
  glGetIntegerv(GL_NAME_STACK_DEPTH, v);
  printf("name stack depth %d\n", v[0]);
  print_hits("clipped, raster position, bitmap", glRenderMode(GL_RENDER));

  /* Overflow: a buffer too small for the records. */
  glSelectBuffer(4, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  projection(0, 0, 0);
  scene();
  printf("overflowed: %d\n", glRenderMode(GL_RENDER));

  /* Errors. */
  glRenderMode(GL_SELECT);
  glInitNames();
  glPopName();
  print_errors("pop an empty stack");
  glLoadName(1);
  print_errors("load into an empty stack");
  glSelectBuffer(256, buffer);
  print_errors("select buffer in selection mode");
  glRenderMode(GL_RENDER);
  glPushName(3); /* ignored outside selection mode */
  glGetIntegerv(GL_NAME_STACK_DEPTH, v);
  printf("outside selection: depth %d\n", v[0]);
  glRenderMode(0x1234);
  print_errors("bad mode");

  /* The scene as it looks. */
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  projection(0, 0, 0);
  scene();
}

int main(int argc, char** argv) {
  struct window w = {SIZE, SIZE, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
