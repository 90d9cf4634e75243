/* Fog: five teapots receding from the eye in grey fog, the fog mode changed by keys — e (GL_EXP),
 * 2 (GL_EXP2), l (GL_LINEAR). */
#include <GL/freeglut.h>
#include <stdlib.h>

static GLint mode = GL_EXP;

static void teapot(GLfloat x, GLfloat y, GLfloat z) {
  glPushMatrix();
  glTranslatef(x, y, z);
  glutSolidTeapot(1.0);
  glPopMatrix();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glFogi(GL_FOG_MODE, mode);
  for (int i = 0; i < 5; ++i) teapot(-3.0f + 1.6f * (float)i, -0.6f + 0.3f * (float)i, -3.0f - 3.0f * (float)i);
  glFlush();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  switch (key) {
    case 'e': mode = GL_EXP; break;
    case '2': mode = GL_EXP2; break;
    case 'l': mode = GL_LINEAR; break;
    case 27: exit(0);
    default: return;
  }
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  static const GLfloat fog_color[] = {0.5f, 0.5f, 0.5f, 1.0f};
  static const GLfloat position[] = {0.5f, 0.5f, 3.0f, 0.0f};
  static const GLfloat diffuse[] = {0.1745f, 0.01175f, 0.01175f, 1.0f};
  static const GLfloat specular[] = {0.727811f, 0.626959f, 0.626959f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 300);
  glutCreateWindow("fog");
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60.0f);
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogf(GL_FOG_DENSITY, 0.12f);
  glHint(GL_FOG_HINT, GL_DONT_CARE);
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 16.0f);
  glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(45.0, 4.0 / 3.0, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
