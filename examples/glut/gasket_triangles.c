/* The Sierpinski gasket by triangle subdivision (000, "Triangle Subdivision"), as the text
 * prints it — divide_triangle's recursion to n = 4, the triangles stored by triangle() and drawn
 * by one glDrawArrays(GL_TRIANGLES, 0, NumVertices) — in C (the text's point2 arithmetic
 * written out) and with client-side arrays in place of the text's vertex buffer and shaders
 * (which come with the GLSL issue), with the text's main() in a 500×500 window. */
#include <GL/glut.h>

typedef struct {
  GLfloat x, y;
} point2;

#define NumTimesToSubdivide 4
#define NumTriangles 81 /* 3^4 */
#define NumVertices (3 * NumTriangles)

static point2 points[NumVertices];
static int n;

static point2 mid(point2 a, point2 b) {
  point2 m = {(a.x + b.x) / 2, (a.y + b.y) / 2};
  return m;
}

/* display one triangle */
static void triangle(point2 a, point2 b, point2 c) {
  static int i = 0;
  points[i] = a;
  points[i + 1] = b;
  points[i + 2] = c;
  i += 3;
}

/* triangle subdivision using vertex numbers */
static void divide_triangle(point2 a, point2 b, point2 c, int m) {
  point2 ab, ac, bc;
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

void myinit(void) {
  /* v: initial triangle vertices; n: number of recursive steps */
  point2 v[3] = {{-1.0f, -1.0f}, {0.0f, 1.0f}, {1.0f, -1.0f}};
  divide_triangle(v[0], v[1], v[2], n);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, points);
  glClearColor(1.0, 1.0, 1.0, 1.0); /* white background */
  glColor3f(1.0, 0.0, 0.0);         /* red triangles */
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, NumVertices);
  glFlush();
}

int main(int argc, char** argv) {
  n = NumTimesToSubdivide;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(500, 500);
  glutCreateWindow("2D Gasket");
  glutDisplayFunc(display);
  myinit();
  glutMainLoop();
  return 0;
}
