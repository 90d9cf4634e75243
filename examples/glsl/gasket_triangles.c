/* The Sierpinski gasket by triangle subdivision, with shaders (000, "Sierpinski Gasket (2D)"):
 * a triangle whose sides' midpoints are joined and whose middle triangle is removed, five
 * times over, each level's triangles put into one buffer and drawn with one glDrawArrays; the
 * vertex shader passes the positions through, the fragment shader colours them red on white. */
#include <GL/glew.h>
#include <GL/glut.h>

#include "init_shader.h"

#define NUM_TIMES_TO_SUBDIVIDE 5
#define NUM_TRIANGLES 243 /* 3 to the power of NUM_TIMES_TO_SUBDIVIDE */
#define NUM_VERTICES (3 * NUM_TRIANGLES)

static const char* vertex_shader =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "void main()\n"
    "{\n"
    "  gl_Position = vPosition;\n"
    "}\n";

static const char* fragment_shader =
    "#version 130\n"
    "void main()\n"
    "{\n"
    "  gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0);\n"
    "}\n";

typedef struct {
  GLfloat x, y;
} point2;

static point2 points[NUM_VERTICES];
static int index_ = 0;

static point2 midpoint(point2 a, point2 b) {
  const point2 m = {(a.x + b.x) / 2.0f, (a.y + b.y) / 2.0f};
  return m;
}

static void triangle(point2 a, point2 b, point2 c) {
  points[index_++] = a;
  points[index_++] = b;
  points[index_++] = c;
}

static void divide_triangle(point2 a, point2 b, point2 c, int count) {
  if (count > 0) {
    /* The midpoints of the sides; the three corner triangles are kept, the middle one not. */
    const point2 v0 = midpoint(a, b), v1 = midpoint(a, c), v2 = midpoint(b, c);
    divide_triangle(a, v0, v1, count - 1);
    divide_triangle(c, v1, v2, count - 1);
    divide_triangle(b, v2, v0, count - 1);
  } else {
    triangle(a, b, c); /* draw a triangle at the end of the recursion */
  }
}

void init(void) {
  const point2 vertices[3] = {{-1.0f, -1.0f}, {0.0f, 1.0f}, {1.0f, -1.0f}};
  GLuint vao, buffer, program, loc;
  divide_triangle(vertices[0], vertices[1], vertices[2], NUM_TIMES_TO_SUBDIVIDE);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof points, points, GL_STATIC_DRAW);
  program = InitShader(vertex_shader, fragment_shader);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 2, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  glClearColor(1.0, 1.0, 1.0, 1.0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, NUM_VERTICES);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA);
  glutInitWindowSize(512, 512);
  glutCreateWindow("Sierpinski Gasket");
  init_glew();
  init();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
