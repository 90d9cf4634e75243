/* Polygon offset: a lit sphere with its wire frame drawn over it, the filled polygons pushed back
 * by glPolygonOffset so that the lines are not lost in the z-fight. */
#include <GL/freeglut.h>

static void display(void) {
  static const GLfloat black[] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat diffuse[] = {0.3f, 0.6f, 0.8f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -4.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glEnable(GL_LIGHTING);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glutSolidSphere(1.2, 18, 12);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 1.0f, 1.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glutSolidSphere(1.2, 18, 12);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  (void)black;
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (GLfloat)w / (GLfloat)h, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 300);
  glutCreateWindow("polygon offset");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
