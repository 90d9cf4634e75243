/* Sub-windows: a 400 x 300 window with two sub-windows, the second holding a third, each with
 * its own context, display and mouse callbacks. Each display prints the window's size, parent
 * and children (and a sub-window's place in its parent) as glutGet reports them; a click in a
 * sub-window (the script's "window N") changes its colour and redisplays it alone. (Not
 * placed from the parent's right or bottom, by negative numbers: freeglut 3.4 counts those
 * from a parent it has not yet been told the size of, and the window lands outside it.) */
#include <GL/freeglut.h>
#include <stdio.h>

static int main_window, left_pane, right_pane, inner_pane;
static int clicks[8];

static void report(const char* name) {
  printf("%s: window %d size %dx%d parent %d children %d", name, glutGetWindow(),
         glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), glutGet(GLUT_WINDOW_PARENT),
         glutGet(GLUT_WINDOW_NUM_CHILDREN));
  /* (A top-level window's place is the window manager's to say.) */
  if (glutGet(GLUT_WINDOW_PARENT) != 0)
    printf(" at %d,%d", glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y));
  printf("\n");
}

static void display_main(void) {
  report("main");
  glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.8f, 0.2f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.9f, -0.9f);
  glVertex2f(0.9f, -0.9f);
  glVertex2f(0.0f, 0.9f);
  glEnd();
  glutSwapBuffers();
}

static void display_pane(void) {
  const int w = glutGetWindow();
  report(w == left_pane ? "left" : w == right_pane ? "right" : "inner");
  const float shade = 0.25f * (float)clicks[w];
  if (w == left_pane) glClearColor(0.8f, shade, 0.1f, 1.0f);
  if (w == right_pane) glClearColor(0.1f, shade, 0.8f, 1.0f);
  if (w == inner_pane) glClearColor(0.1f, 0.8f, shade, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  glutSwapBuffers();
}

static void mouse(int button, int state, int x, int y) {
  if (state != GLUT_DOWN) return;
  printf("click %d in window %d at %d,%d\n", button, glutGetWindow(), x, y);
  ++clicks[glutGetWindow()];
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(400, 300);
  main_window = glutCreateWindow("sub-windows");
  glutDisplayFunc(display_main);
  left_pane = glutCreateSubWindow(main_window, 20, 30, 150, 100);
  glutDisplayFunc(display_pane);
  glutMouseFunc(mouse);
  right_pane = glutCreateSubWindow(main_window, 215, 165, 160, 120);
  glutDisplayFunc(display_pane);
  glutMouseFunc(mouse);
  inner_pane = glutCreateSubWindow(right_pane, 10, 10, 60, 40);
  glutDisplayFunc(display_pane);
  glutMouseFunc(mouse);
  printf("windows %d %d %d %d; no such parent: %d\n", main_window, left_pane, right_pane,
         inner_pane, glutCreateSubWindow(99, 0, 0, 10, 10));
  glutMainLoop();
  return 0;
}
