/* A light that moves: a lit torus seen from a fixed eye, the light's position (marked by a small
 * wire cube) turned about the torus by 30 degrees at each left click, the scene redrawn. */
#include <GL/freeglut.h>

static int spin = 0;

static void display(void) {
  static const GLfloat position[] = {0.0f, 0.0f, 1.5f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glPushMatrix();
  glRotated((double)spin, 1.0, 0.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glTranslated(0.0, 0.0, 1.5);
  glDisable(GL_LIGHTING);
  glColor3f(0.0f, 1.0f, 1.0f);
  glutWireCube(0.1);
  glEnable(GL_LIGHTING);
  glPopMatrix();
  glutSolidTorus(0.275, 0.85, 8, 15);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6 * w / h, 0.6 * w / h, -0.6, 0.6, 1.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void mouse(int button, int state, int x, int y) {
  (void)x;
  (void)y;
  if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
    spin = (spin + 30) % 360;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 320);
  glutCreateWindow("moving light");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMouseFunc(mouse);
  glutMainLoop();
  return 0;
}
