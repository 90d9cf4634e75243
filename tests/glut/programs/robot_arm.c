/* A hierarchical model: a two-segment robot arm, each segment a scaled wire cube, the shoulder
 * turned by s and S, the elbow by e and E (5 degrees a key), each joint a translation, a
 * rotation and a translation on the matrix stack. */
#include <GL/freeglut.h>

static int shoulder = 0, elbow = 0;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(-1.0f, 0.0f, 0.0f);
  glRotatef((GLfloat)shoulder, 0.0f, 0.0f, 1.0f);
  glTranslatef(1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glScalef(2.0f, 0.4f, 1.0f);
  glutWireCube(1.0);
  glPopMatrix();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glRotatef((GLfloat)elbow, 0.0f, 0.0f, 1.0f);
  glTranslatef(1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glScalef(2.0f, 0.4f, 1.0f);
  glutWireCube(1.0);
  glPopMatrix();
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(65.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  switch (key) {
    case 's': shoulder = (shoulder + 5) % 360; break;
    case 'S': shoulder = (shoulder - 5) % 360; break;
    case 'e': elbow = (elbow + 5) % 360; break;
    case 'E': elbow = (elbow - 5) % 360; break;
    default: return;
  }
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 320);
  glutCreateWindow("robot arm");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
