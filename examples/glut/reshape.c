/* Reshaping the window (000, "Reshaping the window" to "Example Reshape"): the reshape callback
 * that preserves shapes by giving the viewport and the world window the same aspect ratio —
 * the world [-2, 2] on the shorter side, stretched on the longer — so that the square drawn
 * stays square however the window is pulled. The text prints the callback alone; its display
 * here draws simple.c's square and a triangle over it, in a double-buffered window. */
#include <GL/glut.h>

void myReshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION); /* switch matrix mode */
  glLoadIdentity();
  if (w <= h)
    gluOrtho2D(-2.0, 2.0, -2.0 * (GLfloat)h / (GLfloat)w, 2.0 * (GLfloat)h / (GLfloat)w);
  else
    gluOrtho2D(-2.0 * (GLfloat)w / (GLfloat)h, 2.0 * (GLfloat)w / (GLfloat)h, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW); /* return to modelview mode */
}

void mydisplay(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0, 1.0, 1.0);
  glBegin(GL_POLYGON);
  glVertex2f(-1.0, -1.0);
  glVertex2f(-1.0, 1.0);
  glVertex2f(1.0, 1.0);
  glVertex2f(1.0, -1.0);
  glEnd();
  glColor3f(1.0, 0.0, 0.0);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.5, -1.5);
  glVertex2f(1.5, -1.5);
  glVertex2f(0.0, 1.9);
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(300, 300);
  glutCreateWindow("reshape");
  glutDisplayFunc(mydisplay);
  glutReshapeFunc(myReshape);
  glutMainLoop();
  return 0;
}
