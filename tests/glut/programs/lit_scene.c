/* A lit scene: a torus, a cone and a sphere under one white light, with a local viewer, their
 * materials' specular highlights; l toggles the light's being a local (positional) one. */
#include <GL/freeglut.h>

static GLfloat w_component = 0.0f;

static void display(void) {
  const GLfloat position[] = {1.0f, 1.0f, 1.0f, w_component};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glPushMatrix();
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glTranslatef(-0.75f, 0.5f, 0.0f);
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTorus(0.275, 0.85, 15, 15);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-0.75f, -0.5f, 0.0f);
  glRotatef(270.0f, 1.0f, 0.0f, 0.0f);
  glutSolidCone(1.0, 2.0, 15, 15);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.75f, 0.0f, -1.0f);
  glutSolidSphere(1.0, 15, 15);
  glPopMatrix();
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= h)
    glOrtho(-2.5, 2.5, -2.5 * (GLfloat)h / (GLfloat)w, 2.5 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
  else
    glOrtho(-2.5 * (GLfloat)w / (GLfloat)h, 2.5 * (GLfloat)w / (GLfloat)h, -2.5, 2.5, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'l') {
    w_component = w_component == 0.0f ? 1.0f : 0.0f;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  static const GLfloat ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat mat_specular[] = {0.8f, 0.8f, 0.8f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 300);
  glutCreateWindow("lit scene");
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
