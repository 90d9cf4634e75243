/* The stencil buffer: a diamond drawn only into the stencil, then a blue sphere where the
 * stencil is 1 and a yellow torus where it is not, both lit. */
#include <GL/freeglut.h>

static void display(void) {
  static const GLfloat yellow[] = {0.45f, 0.45f, 0.0f, 1.0f};
  static const GLfloat blue[] = {0.0f, 0.0f, 0.6f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  /* Where the stencil is 1: the sphere. */
  glStencilFunc(GL_EQUAL, 0x1, 0x1);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  glutSolidSphere(0.5, 15, 15);
  /* Elsewhere: the torus. */
  glStencilFunc(GL_NOTEQUAL, 0x1, 0x1);
  glPushMatrix();
  glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
  glRotatef(45.0f, 0.0f, 1.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, yellow);
  glutSolidTorus(0.275, 0.85, 15, 15);
  glPushMatrix();
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTorus(0.275, 0.85, 15, 15);
  glPopMatrix();
  glPopMatrix();
  glFlush();
}

/* The stencil's diamond, made again at each size. */
static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glClear(GL_STENCIL_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3.0, 3.0, -3.0, 3.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glStencilFunc(GL_ALWAYS, 0x1, 0x1);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_QUADS);
  glVertex2f(-1.0f, 0.0f);
  glVertex2f(0.0f, 1.0f);
  glVertex2f(1.0f, 0.0f);
  glVertex2f(0.0f, -1.0f);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (GLfloat)w / (GLfloat)h, 3.0, 7.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
}

int main(int argc, char** argv) {
  static const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(300, 300);
  glutCreateWindow("stencil");
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glClearStencil(0x0);
  glEnable(GL_STENCIL_TEST);
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
