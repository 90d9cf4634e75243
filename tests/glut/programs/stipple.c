/* Line and polygon stipples: five line patterns, wide stippled lines, a line strip whose pattern
 * runs on across its segments, and a polygon filled through a 32 x 32 fly-shaped stipple. */
#include <GL/freeglut.h>

static void line(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  glBegin(GL_LINES);
  glVertex2f(x1, y1);
  glVertex2f(x2, y2);
  glEnd();
}

static void display(void) {
  static GLubyte fly[128];
  for (int i = 0; i < 128; ++i) fly[i] = (GLubyte)(((i * 37) ^ (i >> 2) * 11) & 0xff);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x0101);
  line(50.0f, 125.0f, 150.0f, 125.0f);
  glLineStipple(1, 0x00FF);
  line(150.0f, 125.0f, 250.0f, 125.0f);
  glLineStipple(1, 0x1C47);
  line(250.0f, 125.0f, 350.0f, 125.0f);
  glLineWidth(5.0f);
  glLineStipple(1, 0x0101);
  line(50.0f, 100.0f, 150.0f, 100.0f);
  glLineStipple(3, 0x1C47);
  line(150.0f, 100.0f, 350.0f, 100.0f);
  glLineWidth(1.0f);
  glLineStipple(1, 0x1C47);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 7; ++i) glVertex2f(50.0f + ((GLfloat)i * 50.0f), 75.0f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonStipple(fly);
  glColor3f(0.2f, 0.8f, 1.0f);
  glRectf(50.0f, 150.0f, 350.0f, 240.0f);
  glDisable(GL_POLYGON_STIPPLE);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(400, 250);
  glutCreateWindow("stipple");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
