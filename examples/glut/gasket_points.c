/* The Sierpinski gasket by points (000, "Gasket Program", in the texts' fixed-function form):
 * from a point inside the triangle, 5,000 times move halfway to a vertex chosen at random
 * and plot the point, in a 500×500 window. The random choices come from a fixed linear
 * congruential generator, so every GL draws the same points. */
#include <GL/glut.h>

static unsigned int seed = 12345u;
static int random_vertex(void) {
  seed = seed * 1103515245u + 12345u;
  return (int)((seed >> 16) % 3u);
}

void myinit(void) {
  glClearColor(1.0, 1.0, 1.0, 1.0); /* white background */
  glColor3f(1.0, 0.0, 0.0);         /* draw in red */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 50.0, 0.0, 50.0);
  glMatrixMode(GL_MODELVIEW);
}

void display(void) {
  GLfloat vertices[3][2] = {{0.0, 0.0}, {25.0, 50.0}, {50.0, 0.0}}; /* a triangle */
  GLfloat p[2] = {7.5, 5.0}; /* an arbitrary point inside it */
  int j, k;
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_POINTS);
  for (k = 0; k < 5000; k++) {
    j = random_vertex();
    p[0] = (p[0] + vertices[j][0]) / 2.0f; /* halfway to the chosen vertex */
    p[1] = (p[1] + vertices[j][1]) / 2.0f;
    glVertex2fv(p);
  }
  glEnd();
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(500, 500);
  glutCreateWindow("Sierpinski Gasket");
  glutDisplayFunc(display);
  myinit();
  glutMainLoop();
  return 0;
}
