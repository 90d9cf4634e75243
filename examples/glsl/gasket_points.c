/* The Sierpinski gasket by points, with shaders (000, "Gasket Program"): 5,000 points, each
 * halfway from the last to a vertex of the triangle chosen at random, computed once into a
 * buffer object and drawn with glDrawArrays(GL_POINTS, ...); the vertex shader passes the
 * positions through, the fragment shader colours them red on white. The random choices come
 * from a fixed linear congruential generator, so every GL draws the same points. */
#include <GL/glew.h>
#include <GL/glut.h>

#include "init_shader.h"

#define NUM_POINTS 5000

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

static unsigned int seed = 12345u;
static int random_vertex(void) {
  seed = seed * 1103515245u + 12345u;
  return (int)((seed >> 16) % 3u);
}

void init(void) {
  static GLfloat points[NUM_POINTS][2];
  static const GLfloat vertices[3][2] = {{-1.0f, -1.0f}, {0.0f, 1.0f}, {1.0f, -1.0f}};
  GLuint vao, buffer, program, loc;
  int i;
  /* An arbitrary point inside the triangle, then each halfway to a random vertex. */
  points[0][0] = 0.25f;
  points[0][1] = 0.50f;
  for (i = 1; i < NUM_POINTS; ++i) {
    const int j = random_vertex();
    points[i][0] = (points[i - 1][0] + vertices[j][0]) / 2.0f;
    points[i][1] = (points[i - 1][1] + vertices[j][1]) / 2.0f;
  }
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
  glDrawArrays(GL_POINTS, 0, NUM_POINTS);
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
