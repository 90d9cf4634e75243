/* Blending: two overlapping translucent triangles, yellow and cyan, each at alpha 0.75, drawn
 * with (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); t swaps which is drawn first, and so which colour
 * the overlap takes after. */
#include <GL/freeglut.h>

static int left_first = 1;

static void left_triangle(void) {
  glBegin(GL_TRIANGLES);
  glColor4f(1.0f, 1.0f, 0.0f, 0.75f);
  glVertex3f(0.1f, 0.9f, 0.0f);
  glVertex3f(0.1f, 0.1f, 0.0f);
  glVertex3f(0.7f, 0.5f, 0.0f);
  glEnd();
}

static void right_triangle(void) {
  glBegin(GL_TRIANGLES);
  glColor4f(0.0f, 1.0f, 1.0f, 0.75f);
  glVertex3f(0.9f, 0.9f, 0.0f);
  glVertex3f(0.3f, 0.5f, 0.0f);
  glVertex3f(0.9f, 0.1f, 0.0f);
  glEnd();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  if (left_first) {
    left_triangle();
    right_triangle();
  } else {
    right_triangle();
    left_triangle();
  }
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= h)
    gluOrtho2D(0.0, 1.0, 0.0, (GLdouble)h / w);
  else
    gluOrtho2D(0.0, (GLdouble)w / h, 0.0, 1.0);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 't') {
    left_first = !left_first;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(240, 240);
  glutCreateWindow("alpha");
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glShadeModel(GL_FLAT);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
