/* gluUnProject: each left click's window point taken back to object coordinates at the near and
 * far planes, through the projection, model-view and viewport in force, and printed. */
#include <GL/freeglut.h>
#include <stdio.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glutWireCube(1.0);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (GLfloat)w / (GLfloat)h, 1.0, 100.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(2.0, 1.5, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void mouse(int button, int state, int x, int y) {
  GLint viewport[4];
  GLdouble modelview[16], projection[16], wx, wy, wz;
  if (button != GLUT_LEFT_BUTTON || state != GLUT_DOWN) return;
  glGetIntegerv(GL_VIEWPORT, viewport);
  glGetDoublev(GL_MODELVIEW_MATRIX, modelview);
  glGetDoublev(GL_PROJECTION_MATRIX, projection);
  const GLint real_y = viewport[3] - (GLint)y - 1;
  printf("window %d,%d\n", x, real_y);
  gluUnProject((GLdouble)x, (GLdouble)real_y, 0.0, modelview, projection, viewport, &wx, &wy, &wz);
  printf(" at z 0: %.4f %.4f %.4f\n", wx, wy, wz);
  gluUnProject((GLdouble)x, (GLdouble)real_y, 1.0, modelview, projection, viewport, &wx, &wy, &wz);
  printf(" at z 1: %.4f %.4f %.4f\n", wx, wy, wz);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(200, 150);
  glutCreateWindow("unproject");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMouseFunc(mouse);
  glutMainLoop();
  return 0;
}
