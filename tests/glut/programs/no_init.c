/* A GLUT call before glutInit: GLUT's message and exit 1, as freeglut has them. */
#include <GL/glut.h>

int main(void) {
  glutCreateWindow("no glutInit");
  return 0;
}
