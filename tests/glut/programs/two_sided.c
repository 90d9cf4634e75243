/* Two-sided lighting: an open cylinder (a GLU quadric without caps), tilted so that its
 * inside shows through its open end, lit with GL_LIGHT_MODEL_TWO_SIDE — the outside with the front
 * material, the inside with the back one; key t switches two-sided lighting off (the inside
 * then lit as the outside, with its normals facing away). */
#include <GL/freeglut.h>

static GLUquadric* quadric;
static int two_sided = 1;

static void display(void) {
  static const GLfloat front[] = {0.2f, 0.6f, 1.0f, 1.0f};
  static const GLfloat back[] = {1.0f, 0.5f, 0.1f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_sided ? GL_TRUE : GL_FALSE);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, front);
  glMaterialfv(GL_BACK, GL_DIFFUSE, back);
  glPushMatrix();
  glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(15.0f, 0.0f, 1.0f, 0.0f);
  glTranslatef(0.0f, 0.0f, -1.0f);
  gluCylinder(quadric, 0.8, 0.8, 2.0, 32, 8);
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 't') {
    two_sided = !two_sided;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {1.0f, 1.0f, 3.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 240);
  glutCreateWindow("two-sided lighting");
  quadric = gluNewQuadric();
  gluQuadricNormals(quadric, GLU_SMOOTH);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
