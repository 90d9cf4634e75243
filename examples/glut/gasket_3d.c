/* The 3D Sierpinski gasket (000, "3D Gasket" and "Hidden-Surface Removal"), as the text prints
 * it: each face of a tetrahedron subdivided by divide_triangle, its four faces red, green, blue
 * and black, drawn with the z-buffer (GLUT_DEPTH, GL_DEPTH_TEST, cleared with the colour), in a
 * 500×500 window. In C; the text's tetrahedron() sets glColor3f before each face's
 * triangles, which the stored points of its triangle() would not see, so here triangle() draws
 * at once, as the text's earlier immediate-mode edition does. */
#include <GL/glut.h>

typedef struct {
  GLfloat x, y, z;
} point3;

static point3 v[4] = {{0.0f, 0.0f, -1.0f},
                      {0.0f, 0.942809f, 0.333333f},
                      {-0.816497f, -0.471405f, 0.333333f},
                      {0.816497f, -0.471405f, 0.333333f}};
static int n = 3;

static point3 mid(point3 a, point3 b) {
  point3 m = {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
  return m;
}

/* display one triangle */
static void triangle(point3 a, point3 b, point3 c) {
  glBegin(GL_TRIANGLES);
  glVertex3fv(&a.x);
  glVertex3fv(&b.x);
  glVertex3fv(&c.x);
  glEnd();
}

/* triangle subdivision using vertex numbers */
static void divide_triangle(point3 a, point3 b, point3 c, int m) {
  point3 ab, ac, bc;
  if (m > 0) {
    ab = mid(a, b);
    ac = mid(a, c);
    bc = mid(b, c);
    divide_triangle(a, ab, ac, m - 1);
    divide_triangle(c, ac, bc, m - 1);
    divide_triangle(b, bc, ab, m - 1);
  }
  /* else, draw triangle at end of recursion */
  else
    triangle(a, b, c);
}

static void tetrahedron(int m) {
  glColor3f(1.0, 0.0, 0.0);
  divide_triangle(v[0], v[1], v[2], m);
  glColor3f(0.0, 1.0, 0.0);
  divide_triangle(v[3], v[2], v[1], m);
  glColor3f(0.0, 0.0, 1.0);
  divide_triangle(v[0], v[3], v[1], m);
  glColor3f(0.0, 0.0, 0.0);
  divide_triangle(v[0], v[2], v[3], m);
}

void myinit(void) {
  glClearColor(1.0, 1.0, 1.0, 1.0);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(-30, 1, 0, 0); /* a little from above, so that every face shows */
  glRotatef(20, 0, 1, 0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  tetrahedron(n);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(500, 500);
  glutCreateWindow("3D Gasket");
  glutDisplayFunc(display);
  myinit();
  glutMainLoop();
  return 0;
}
