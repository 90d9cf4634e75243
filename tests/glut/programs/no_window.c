/* glutSwapBuffers with no current window: GLUT's message and exit 1, as freeglut has them. */
#include <GL/glut.h>

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutSwapBuffers();
  return 0;
}
