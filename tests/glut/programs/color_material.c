/* glColorMaterial: a lit sphere whose diffuse reflectance follows glColor; the left, middle and
 * right buttons raise the red, green and blue of it by a fifth (back to 0 past 1). */
#include <GL/freeglut.h>

static GLfloat diffuse[4] = {0.5f, 0.5f, 0.5f, 1.0f};

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor4fv(diffuse);
  glutSolidSphere(1.0, 20, 16);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= h)
    glOrtho(-1.5, 1.5, -1.5 * (GLfloat)h / (GLfloat)w, 1.5 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
  else
    glOrtho(-1.5 * (GLfloat)w / (GLfloat)h, 1.5 * (GLfloat)w / (GLfloat)h, -1.5, 1.5, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void mouse(int button, int state, int x, int y) {
  (void)x;
  (void)y;
  if (state != GLUT_DOWN || button > 2) return;
  diffuse[button] += 0.2f;
  if (diffuse[button] > 1.0f) diffuse[button] = 0.0f;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  static const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 240);
  glutCreateWindow("color material");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMouseFunc(mouse);
  glutMainLoop();
  return 0;
}
