/* A window asking for an OpenGL 3.2 core-profile context: Facet's GL is 1.5, so GLUT refuses
 * it with freeglut's message and exit 1 (until the GLSL issue brings later versions). */
#include <GL/freeglut.h>

static void display(void) {}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitContextVersion(3, 2);
  glutInitContextProfile(GLUT_CORE_PROFILE);
  glutCreateWindow("core profile");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
