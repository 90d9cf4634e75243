/* A menu (000, "Menus" to "Menu actions"), on the mouse-drawn squares of squares.c: main
 * creates the menu with glutCreateMenu(mymenu), adds the entries "clear screen" (1) and "exit"
 * (2), and attaches it to the right button; the menu callback clears the window for the first
 * and ends the program for the second. The left button draws a square at the mouse, and so
 * does moving it with the button held.
 *
 * Corrected as SPEC.md says: the printing's glutAddmenuEntry and gluAddMenuEntry are
 * glutAddMenuEntry, the entries' names are strings, and glClear() takes the buffer to clear
 * (GL_COLOR_BUFFER_BIT), followed by glFlush so that the single-buffered window shows it. */
#include <GL/glut.h>
#include <stdlib.h>

static GLsizei w = 400, h = 400; /* the window's size */
static const GLfloat size = 4.0; /* half a square's side */

void drawSquare(int x, int y) {
  y = h - y; /* invert y position */
  glColor3ub((GLubyte)(x * 3 % 256), (GLubyte)(y * 11 % 256), 120);
  glBegin(GL_POLYGON);
  glVertex2f(x + size, y + size);
  glVertex2f(x - size, y + size);
  glVertex2f(x - size, y - size);
  glVertex2f(x + size, y - size);
  glEnd();
  glFlush();
}

void mymouse(int btn, int state, int x, int y) {
  if (btn == GLUT_LEFT_BUTTON && state == GLUT_DOWN) drawSquare(x, y);
}

void mymenu(int id) {
  if (id == 1) {
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
  }
  if (id == 2) exit(0);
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
  int menu_id;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(w, h);
  glutCreateWindow("menu");
  glClearColor(0.1, 0.1, 0.3, 1.0);
  glutDisplayFunc(mydisplay);
  glutReshapeFunc(myReshape);
  glutMouseFunc(mymouse);
  glutMotionFunc(drawSquare);

  menu_id = glutCreateMenu(mymenu);
  glutAddMenuEntry("clear screen", 1);
  glutAddMenuEntry("exit", 2);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  (void)menu_id;

  glutMainLoop();
  return 0;
}
