/* Vertex arrays: six triangles' worth of vertices and colours in interleaved and separate client
 * arrays, drawn by glDrawArrays, glDrawElements and glArrayElement in turn (key a cycles). */
#include <GL/freeglut.h>

static const GLint vertices[] = {25, 25, 100, 325, 175, 25, 175, 325, 250, 25, 325, 325};
static const GLfloat colors[] = {1.0f, 0.2f, 0.2f, 0.2f, 0.2f, 1.0f, 0.8f, 1.0f, 0.2f,
                                 0.75f, 0.75f, 0.75f, 0.35f, 0.35f, 0.35f, 0.5f, 0.5f, 0.5f};
static const GLubyte strip[] = {0, 1, 2, 3, 4, 5};
static int method = 0;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  if (method == 0) {
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
  } else if (method == 1) {
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, strip);
  } else {
    glBegin(GL_TRIANGLES);
    glArrayElement(2);
    glArrayElement(3);
    glArrayElement(5);
    glEnd();
  }
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'a') {
    method = (method + 1) % 3;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(350, 350);
  glutCreateWindow("vertex arrays");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_SMOOTH);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColorPointer(3, GL_FLOAT, 0, colors);
  glVertexPointer(2, GL_INT, 0, vertices);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
