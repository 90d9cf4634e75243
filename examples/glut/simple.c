/* simple.c — the texts' first OpenGL program (000:880–1070): a white square on a black
 * background, in a single-buffered window, with the main() of "simple.c revisited".
 *
 * Corrected as SPEC.md says: glutInit is called before the window is made (the first printing
 * has none, and GLUT refuses a window without it), GL_QUAD; is GL_QUADS), the second vertex
 * (-0,5, 0,5) is (-0.5, 0.5), and the display callback ends with glFlush, which shows a
 * single-buffered window what was drawn.
 *
 *   cc simple.c -lglut -lGL && ./a.out
 */
#include <GL/glut.h>

void mydisplay(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_QUADS);
  glVertex2f(-0.5, -0.5);
  glVertex2f(-0.5, 0.5);
  glVertex2f(0.5, 0.5);
  glVertex2f(0.5, -0.5);
  glEnd();
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(500, 500);
  glutInitWindowPosition(0, 0);
  glutCreateWindow("simple");
  glutDisplayFunc(mydisplay);
  glutMainLoop();
  return 0;
}
