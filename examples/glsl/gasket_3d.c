/* The Sierpinski gasket in three dimensions, with shaders (000, "Three-dimensional
 * Applications" and "Hidden-Surface Removal"): a tetrahedron subdivided three times, each
 * small tetrahedron's four faces in four colours, a colour attribute beside the position in
 * one buffer; the z-buffer decides what is seen (GLUT_DEPTH, glEnable(GL_DEPTH_TEST), both
 * buffers cleared). The vertex shader passes position and colour through. */
#include <GL/glew.h>
#include <GL/glut.h>

#include "init_shader.h"

#define NUM_TIMES_TO_SUBDIVIDE 3
#define NUM_TETRAHEDRONS 64 /* 4 to the power of NUM_TIMES_TO_SUBDIVIDE */
#define NUM_VERTICES (4 * 3 * NUM_TETRAHEDRONS)

static const char* vertex_shader =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "in vec3 vColor;\n"
    "out vec4 color;\n"
    "void main()\n"
    "{\n"
    "  gl_Position = vPosition;\n"
    "  color = vec4(vColor, 1.0);\n"
    "}\n";

static const char* fragment_shader =
    "#version 130\n"
    "in vec4 color;\n"
    "void main()\n"
    "{\n"
    "  gl_FragColor = color;\n"
    "}\n";

typedef struct {
  GLfloat x, y, z;
} point3;

static point3 points[NUM_VERTICES];
static point3 colors[NUM_VERTICES];
static int index_ = 0;

static point3 midpoint(point3 a, point3 b) {
  const point3 m = {(a.x + b.x) / 2.0f, (a.y + b.y) / 2.0f, (a.z + b.z) / 2.0f};
  return m;
}

static void triangle(point3 a, point3 b, point3 c, int color) {
  static const point3 base_colors[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
  const point3 v[3] = {a, b, c};
  int k;
  for (k = 0; k < 3; ++k) {
    colors[index_] = base_colors[color];
    points[index_++] = v[k];
  }
}

static void tetra(point3 a, point3 b, point3 c, point3 d) {
  triangle(a, b, c, 0);
  triangle(a, c, d, 1);
  triangle(a, d, b, 2);
  triangle(b, d, c, 3);
}

static void divide_tetra(point3 a, point3 b, point3 c, point3 d, int count) {
  if (count > 0) {
    const point3 v0 = midpoint(a, b), v1 = midpoint(a, c), v2 = midpoint(a, d);
    const point3 v3 = midpoint(b, c), v4 = midpoint(c, d), v5 = midpoint(b, d);
    divide_tetra(a, v0, v1, v2, count - 1);
    divide_tetra(v0, b, v3, v5, count - 1);
    divide_tetra(v1, v3, c, v4, count - 1);
    divide_tetra(v2, v5, v4, d, count - 1);
  } else {
    tetra(a, b, c, d); /* draw a tetrahedron at the end of the recursion */
  }
}

void init(void) {
  const point3 vertices[4] = {{0.0f, 0.0f, -1.0f},
                              {0.0f, 0.942809f, 0.333333f},
                              {-0.816497f, -0.471405f, 0.333333f},
                              {0.816497f, -0.471405f, 0.333333f}};
  GLuint vao, buffer, program, loc;
  divide_tetra(vertices[0], vertices[1], vertices[2], vertices[3], NUM_TIMES_TO_SUBDIVIDE);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof points + sizeof colors, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof points, points);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof points, sizeof colors, colors);
  program = InitShader(vertex_shader, fragment_shader);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  loc = (GLuint)glGetAttribLocation(program, "vColor");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(sizeof points));
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0, 1.0, 1.0, 1.0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, NUM_VERTICES);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(512, 512);
  glutCreateWindow("Sierpinski Gasket");
  init_glew();
  init();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
