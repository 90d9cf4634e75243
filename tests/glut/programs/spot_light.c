/* A spotlight on a tessellated floor: GL_SPOT_CUTOFF, GL_SPOT_EXPONENT and attenuation
 * (constant, linear, quadratic) on a 40 x 40 grid of quadrilaterals lit per vertex, with a
 * sphere under the light; the arrow keys turn the spot's direction, key a adds quadratic
 * attenuation. */
#include <GL/freeglut.h>

static GLfloat direction[] = {0.0f, -1.0f, 0.0f};
static GLfloat quadratic = 0.0f;

static void display(void) {
  static const GLfloat position[] = {0.0f, 3.0f, 0.0f, 1.0f};
  static const GLfloat floor_diffuse[] = {0.8f, 0.8f, 0.7f, 1.0f};
  static const GLfloat ball_diffuse[] = {0.9f, 0.3f, 0.2f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, quadratic);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, floor_diffuse);
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (int i = 0; i < 40; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= 40; ++j) {
      glVertex3f(-4.0f + 0.2f * (GLfloat)j, 0.0f, -4.0f + 0.2f * (GLfloat)i);
      glVertex3f(-4.0f + 0.2f * (GLfloat)j, 0.0f, -4.0f + 0.2f * (GLfloat)(i + 1));
    }
    glEnd();
  }
  glMaterialfv(GL_FRONT, GL_DIFFUSE, ball_diffuse);
  glPushMatrix();
  glTranslatef(0.8f, 0.5f, 0.5f);
  glutSolidSphere(0.5, 24, 16);
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (GLdouble)w / (GLdouble)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 4.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void special(int key, int x, int y) {
  (void)x;
  (void)y;
  if (key == GLUT_KEY_LEFT) direction[0] -= 0.3f;
  if (key == GLUT_KEY_RIGHT) direction[0] += 0.3f;
  if (key == GLUT_KEY_UP) direction[2] -= 0.3f;
  if (key == GLUT_KEY_DOWN) direction[2] += 0.3f;
  glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'a') {
    quadratic = 0.05f;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat dim[] = {0.1f, 0.1f, 0.1f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("spot light");
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.6f);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutSpecialFunc(special);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
