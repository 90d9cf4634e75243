/* A small solar system: a wire sun and a planet on its year and day, turned by d, D (day) and
 * y, Y (year), the planet's orbit a rotation, a translation and its own rotation. */
#include <GL/freeglut.h>

static int year = 0, day = 0;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glPushMatrix();
  glutWireSphere(1.0, 20, 16);
  glRotatef((GLfloat)year, 0.0f, 1.0f, 0.0f);
  glTranslatef(2.0f, 0.0f, 0.0f);
  glRotatef((GLfloat)day, 0.0f, 1.0f, 0.0f);
  glutWireSphere(0.2, 10, 8);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  switch (key) {
    case 'd': day = (day + 10) % 360; break;
    case 'D': day = (day - 10) % 360; break;
    case 'y': year = (year + 5) % 360; break;
    case 'Y': year = (year - 5) % 360; break;
    default: return;
  }
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 320);
  glutCreateWindow("planet");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
