/* Several viewports in one window, as modelling programs show a model: the same lit
 * dodecahedron and wire cube from the front, the top and the side in orthographic views and
 * in perspective in the fourth quarter, each quarter cleared inside the scissor rectangle to a
 * colour of its own; reshape keeps the four quarters. Double-buffered. */
#include <GL/freeglut.h>

static int width = 320, height = 320;

static void model(void) {
  glEnable(GL_LIGHTING);
  glPushMatrix();
  glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
  glScalef(0.55f, 0.55f, 0.55f);
  glutSolidDodecahedron();
  glPopMatrix();
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 1.0f, 0.4f);
  glutWireCube(2.4);
}

static void quarter(int i, GLfloat r, GLfloat g, GLfloat b) {
  const int x = (i % 2) * width / 2, y = (i / 2) * height / 2;
  glViewport(x, y, width / 2, height / 2);
  glScissor(x, y, width / 2, height / 2);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(r, g, b, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (i == 3)
    gluPerspective(40.0, 1.0, 1.0, 20.0);
  else
    glOrtho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void display(void) {
  static const GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
  quarter(0, 0.1f, 0.1f, 0.2f); /* front */
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  model();
  quarter(1, 0.1f, 0.2f, 0.1f); /* top */
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  model();
  quarter(2, 0.2f, 0.1f, 0.1f); /* side */
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glRotatef(-90.0f, 0.0f, 1.0f, 0.0f);
  model();
  quarter(3, 0.15f, 0.15f, 0.15f); /* perspective */
  gluLookAt(4.0, 3.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  model();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  width = w;
  height = h;
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(width, height);
  glutCreateWindow("viewports");
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
