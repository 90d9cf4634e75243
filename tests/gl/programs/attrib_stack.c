/* The attribute stacks: glPushAttrib with single groups, several, and GL_ENABLE_BIT, state
 * changed and then popped back, as read by glGet and as drawn;
 * glPushClientAttrib with the pixel-store modes and the vertex arrays; pushes inside a display
 * list; overflow and underflow. */
#include "window.h"

static void square(float x, float y) {
  glBegin(GL_QUADS);
  glVertex2f(x, y);
  glVertex2f(x + 40, y);
  glVertex2f(x + 40, y + 40);
  glVertex2f(x, y + 40);
  glEnd();
}

static void print_state(const char* when) {
  GLfloat color[4], width;
  GLint func, vp[4], align, mode;
  glGetFloatv(GL_CURRENT_COLOR, color);
  glGetFloatv(GL_LINE_WIDTH, &width);
  glGetIntegerv(GL_DEPTH_FUNC, &func);
  glGetIntegerv(GL_VIEWPORT, vp);
  glGetIntegerv(GL_PACK_ALIGNMENT, &align);
  glGetIntegerv(GL_MATRIX_MODE, &mode);
  printf("%s: color %.3g %.3g %.3g line %.3g depth func 0x%x viewport %d %d %d %d pack %d mode 0x%x "
         "blend %d depth %d cull %d light0 %d vertex array %d\n",
         when, color[0], color[1], color[2], width, func, vp[0], vp[1], vp[2], vp[3], align, mode,
         glIsEnabled(GL_BLEND), glIsEnabled(GL_DEPTH_TEST), glIsEnabled(GL_CULL_FACE),
         glIsEnabled(GL_LIGHT0), glIsEnabled(GL_VERTEX_ARRAY));
}

void init(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, 300, 0, 200);
  glMatrixMode(GL_MODELVIEW);
}

void display(void) {
  int i;
  GLuint list;
  GLfloat v[] = {0, 0, 1, 0, 1, 1};
  glClear(GL_COLOR_BUFFER_BIT);
  print_state("start");

  glColor3f(1, 0, 0);
  glPushAttrib(GL_CURRENT_BIT);
  glColor3f(0, 1, 0);
  square(10, 10);
  glPopAttrib();
  square(60, 10); /* red again */

  /* (Before the push of GL_LIGHTING_BIT below: after that one's pop, Mesa 22's later pops of
   * GL_CURRENT_BIT leave the current colour as it was set after the push, against the spec;
   * context_test.cpp holds Facet to it.) */
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glMatrixMode(GL_PROJECTION);
  glColor3f(0, 0, 1);
  glShadeModel(GL_FLAT);
  glClearColor(1, 1, 0, 1);
  glPopAttrib();
  print_state("all popped");
  square(110, 10);

  /* (GL_LIGHTING_BIT too: Mesa 22's GL_ENABLE_BIT alone leaves the lights' enables as they
   * are at glPopAttrib, against GL 1.5 table 6.x; context_test.cpp holds Facet to the spec.) */
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT | GL_LINE_BIT | GL_DEPTH_BUFFER_BIT |
               GL_VIEWPORT_BIT);
  glEnable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHT0);
  glLineWidth(5);
  glDepthFunc(GL_GREATER);
  glViewport(0, 0, 150, 100);
  print_state("pushed and changed");
  square(10, 100); /* in the small viewport */
  glPopAttrib();
  print_state("popped");


  glPixelStorei(GL_PACK_ALIGNMENT, 2);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  print_state("client pushed");
  glPopClientAttrib();
  print_state("client popped");

  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPushAttrib(GL_CURRENT_BIT);
  glColor3f(1, 0, 1);
  square(160, 10);
  glPopAttrib();
  glEndList();
  glCallList(list);
  square(210, 10); /* red: the list's pop put it back */

  for (i = 0; i < 20; ++i) glPushAttrib(GL_CURRENT_BIT);
  print_errors("20 pushes");
  for (i = 0; i < 20; ++i) glPopAttrib();
  print_errors("20 pops");
  glPopClientAttrib();
  print_errors("client pop on empty");
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {300, 200, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
