/* Display lists: a list compiled with GL_COMPILE and called many times under different
 * matrices, a list made with GL_COMPILE_AND_EXECUTE, nested lists, glCallLists with a list
 * base and several index types, a list that changes state (colour, shade model), and the
 * errors: glNewList inside a list, glEndList without one, an unused name called. */
#include "window.h"

static GLuint base;

void init(void) {
  GLuint petal;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-10, 10, -10, 10);
  glMatrixMode(GL_MODELVIEW);

  base = glGenLists(4);
  printf("glGenLists(4) > 0: %d, glIsList: %d %d\n", base > 0, glIsList(base), glIsList(base + 7));
  petal = base;
  glNewList(petal, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.5f, 0);
  glVertex2f(0, 0);
  glColor3f(1, 1, 0);
  glVertex2f(1, 4);
  glVertex2f(-1, 4);
  glEnd();
  glEndList();

  glNewList(base + 1, GL_COMPILE); /* a flower: eight petals, nested */
  {
    int i;
    for (i = 0; i < 8; ++i) {
      glRotatef(45, 0, 0, 1);
      glCallList(petal);
    }
  }
  glEndList();

  glNewList(base + 2, GL_COMPILE); /* state only */
  glShadeModel(GL_FLAT);
  glColor3f(0.2f, 0.4f, 1.0f);
  glEndList();

  glNewList(base + 3, GL_COMPILE);
  glNewList(99, GL_COMPILE); /* an error: not compiled, raised now */
  glRectf(-1, -1, 1, 1);
  glEndList();
  print_errors("after the lists");
  glEndList();
  print_errors("glEndList without glNewList");
}

void display(void) {
  GLubyte ubytes[3] = {1, 3, 2};
  GLshort shorts[2] = {2, 3};
  glClear(GL_COLOR_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(-5, 5, 0);
  glCallList(base + 1);
  glPopMatrix();

  glListBase(base);
  glPushMatrix();
  glTranslatef(5, 5, 0);
  glScalef(0.6f, 0.6f, 1);
  glCallLists(3, GL_UNSIGNED_BYTE, ubytes); /* the flower, the square, the state */
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-5, -5, 0);
  glCallLists(2, GL_SHORT, shorts);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(0, 0);
  glColor3f(0, 1, 0);
  glVertex2f(3, 0);
  glColor3f(0, 0, 1); /* flat: the last vertex's colour */
  glVertex2f(0, 3);
  glEnd();
  glPopMatrix();
  glListBase(0);
  glCallList(12345); /* unused: nothing */

  glShadeModel(GL_SMOOTH);
  glNewList(base + 3, GL_COMPILE_AND_EXECUTE); /* replaces the list, and draws now */
  glColor3f(0.5f, 0.5f, 0.5f);
  glRectf(3, -9, 9, -3);
  glEndList();
  glPushMatrix();
  glTranslatef(-1, 1, 0);
  glCallList(base + 3);
  glPopMatrix();
  glDeleteLists(base, 4);
  printf("after glDeleteLists: %d\n", glIsList(base + 1));
  print_errors("display");
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {300, 300, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
