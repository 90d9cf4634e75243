/* Clipping planes: a wire sphere cut by two user clip planes, y < 0 and x < 0 removed, leaving a
 * quarter. */
#include <GL/freeglut.h>

static void display(void) {
  static const GLdouble below[4] = {0.0, 1.0, 0.0, 0.0};
  static const GLdouble left[4] = {1.0, 0.0, 0.0, 0.0};
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glClipPlane(GL_CLIP_PLANE0, below);
  glEnable(GL_CLIP_PLANE0);
  glClipPlane(GL_CLIP_PLANE1, left);
  glEnable(GL_CLIP_PLANE1);
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  glutWireSphere(1.0, 20, 16);
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(300, 300);
  glutCreateWindow("clip planes");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
