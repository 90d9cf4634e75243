/* Drawing squares at the cursor (000, "Using the mouse position" to "Using the keyboard"): a small
 * square at the mouse each time the left button goes down and, through
 * glutMotionFunc(drawSquare), wherever the mouse moves while a button is held; the right button,
 * q or Q ends the program.
 *
 * The text's drawSquare stores each square's corners in a points array for its shaders; here
 * each square is drawn at once, its corners in the same order, by glBegin(GL_POLYGON) in window
 * coordinates (gluOrtho2D(0, w, 0, h) from the reshape callback, which keeps the height h that
 * inverts y). The text's display callback is empty; this one clears the window once, so that
 * the squares are drawn on black wherever the program runs. Corrected as SPEC.md says: the
 * keyboard callback takes (key, x, y) and compares characters ('Q', 'q'), and the logical or is
 * ||, where the printing lost them. */
#include <GL/glut.h>
#include <stdlib.h>

static GLsizei w = 500, h = 500; /* the window's size */
static const GLfloat size = 3.0; /* half a square's side */

void drawSquare(int x, int y) {
  y = h - y; /* invert y position */
  glColor3ub((GLubyte)(x * 7 % 256), (GLubyte)(y * 5 % 256), 200);
  glBegin(GL_POLYGON);
  glVertex2f(x + size, y + size);
  glVertex2f(x - size, y + size);
  glVertex2f(x - size, y - size);
  glVertex2f(x + size, y - size);
  glEnd();
  glFlush();
}

void mymouse(int btn, int state, int x, int y) {
  if (btn == GLUT_RIGHT_BUTTON && state == GLUT_DOWN) exit(0);
  if (btn == GLUT_LEFT_BUTTON && state == GLUT_DOWN) drawSquare(x, y);
}

void mykey(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'Q' || key == 'q') exit(0);
}

void myReshape(int width, int height) {
  w = width;
  h = height;
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
  glMatrixMode(GL_MODELVIEW);
}

void mydisplay(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(w, h);
  glutCreateWindow("square");
  glutDisplayFunc(mydisplay);
  glutReshapeFunc(myReshape);
  glutMouseFunc(mymouse);
  glutMotionFunc(drawSquare);
  glutKeyboardFunc(mykey);
  glutMainLoop();
  return 0;
}
