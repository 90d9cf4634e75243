/* Logical operations: rubber-band rectangles drawn with GL_XOR over a picture — each drawn
 * twice erases itself, as interactive programs draw them — with a press, motion and release of
 * the left button; GL_INVERT, GL_AND and GL_OR rectangles beside them. */
#include <GL/freeglut.h>

static int anchor_x, anchor_y, last_x, last_y, dragging = 0;
static int h = 200;

static void band(int x0, int y0, int x1, int y1) {
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2i(x0, h - y0);
  glVertex2i(x1, h - y0);
  glVertex2i(x1, h - y1);
  glVertex2i(x0, h - y1);
  glEnd();
  glDisable(GL_COLOR_LOGIC_OP);
  glFlush();
}

static void display(void) {
  static const GLenum ops[3] = {GL_INVERT, GL_AND, GL_OR};
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; i < 8; ++i) {
    glColor3ub((GLubyte)(i * 32), (GLubyte)(255 - i * 32), (GLubyte)(i * 16 + 64));
    glRecti(i * 37, 0, i * 37 + 37, 200);
  }
  glEnable(GL_COLOR_LOGIC_OP);
  for (int i = 0; i < 3; ++i) {
    glLogicOp(ops[i]);
    glColor3ub(0xf0, 0x3c, 0x99);
    glRecti(20 + i * 90, 150, 90 + i * 90, 190);
  }
  glDisable(GL_COLOR_LOGIC_OP);
  glFlush();
}

static void mouse(int button, int state, int x, int y) {
  if (button != GLUT_LEFT_BUTTON) return;
  if (state == GLUT_DOWN) {
    anchor_x = last_x = x;
    anchor_y = last_y = y;
    dragging = 1;
  } else if (dragging) {
    band(anchor_x, anchor_y, last_x, last_y);  /* the last band erased */
    dragging = 0;
  }
}

static void motion(int x, int y) {
  if (!dragging) return;
  band(anchor_x, anchor_y, last_x, last_y);
  last_x = x;
  last_y = y;
  band(anchor_x, anchor_y, last_x, last_y);
}

static void reshape(int w, int height) {
  h = height;
  glViewport(0, 0, w, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)height);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(296, 200);
  glutCreateWindow("logic ops");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutMainLoop();
  return 0;
}
