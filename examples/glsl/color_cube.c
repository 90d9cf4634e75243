/* The colour cube with rotation uniforms (000's rotating cube): the cube's six faces, each two
 * triangles in one colour, in a buffer; the vertex shader builds the rotations about x, y and
 * z from the uniform vec3 `theta` (in degrees) the application sends each frame, and the
 * z-buffer hides the back faces. The idle callback turns the cube a step about the chosen
 * axis; the left, middle and right buttons choose x, y and z; 'q' ends the program. The
 * angles move by steps, not by time, so every run draws the same frames. */
#include <GL/glew.h>
#include <GL/glut.h>
#include <stdlib.h>

#include "init_shader.h"

#define NUM_VERTICES 36 /* (6 faces)(2 triangles/face)(3 vertices/triangle) */

static const char* vertex_shader =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "in vec4 vColor;\n"
    "out vec4 color;\n"
    "uniform vec3 theta;\n"
    "void main()\n"
    "{\n"
    "  // The angles in radians, and their cosines and sines.\n"
    "  vec3 angles = radians(theta);\n"
    "  vec3 c = cos(angles);\n"
    "  vec3 s = sin(angles);\n"
    "  // GLSL's matrices are column-major.\n"
    "  mat4 rx = mat4(1.0, 0.0, 0.0, 0.0,\n"
    "                 0.0, c.x, s.x, 0.0,\n"
    "                 0.0, -s.x, c.x, 0.0,\n"
    "                 0.0, 0.0, 0.0, 1.0);\n"
    "  mat4 ry = mat4(c.y, 0.0, -s.y, 0.0,\n"
    "                 0.0, 1.0, 0.0, 0.0,\n"
    "                 s.y, 0.0, c.y, 0.0,\n"
    "                 0.0, 0.0, 0.0, 1.0);\n"
    "  mat4 rz = mat4(c.z, s.z, 0.0, 0.0,\n"
    "                 -s.z, c.z, 0.0, 0.0,\n"
    "                 0.0, 0.0, 1.0, 0.0,\n"
    "                 0.0, 0.0, 0.0, 1.0);\n"
    "  color = vColor;\n"
    "  gl_Position = rz * ry * rx * vPosition;\n"
    "}\n";

static const char* fragment_shader =
    "#version 130\n"
    "in vec4 color;\n"
    "void main()\n"
    "{\n"
    "  gl_FragColor = color;\n"
    "}\n";

typedef struct {
  GLfloat x, y, z, w;
} vec4;

static vec4 points[NUM_VERTICES];
static vec4 colors[NUM_VERTICES];
static int index_ = 0;

/* The cube's corners, and a colour for each. */
static const vec4 vertices[8] = {{-0.5f, -0.5f, 0.5f, 1}, {-0.5f, 0.5f, 0.5f, 1},
                                 {0.5f, 0.5f, 0.5f, 1},   {0.5f, -0.5f, 0.5f, 1},
                                 {-0.5f, -0.5f, -0.5f, 1}, {-0.5f, 0.5f, -0.5f, 1},
                                 {0.5f, 0.5f, -0.5f, 1},  {0.5f, -0.5f, -0.5f, 1}};
static const vec4 vertex_colors[8] = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1},
                                      {0, 0, 1, 1}, {1, 0, 1, 1}, {1, 1, 1, 1}, {0, 1, 1, 1}};

/* A face a-b-c-d as two triangles, in the colour of its corner a. */
static void quad(int a, int b, int c, int d) {
  const int corners[6] = {a, b, c, a, c, d};
  int k;
  for (k = 0; k < 6; ++k) {
    colors[index_] = vertex_colors[a];
    points[index_++] = vertices[corners[k]];
  }
}

static void colorcube(void) {
  quad(1, 0, 3, 2);
  quad(2, 3, 7, 6);
  quad(3, 0, 4, 7);
  quad(6, 5, 1, 2);
  quad(4, 5, 6, 7);
  quad(5, 4, 0, 1);
}

enum { Xaxis = 0, Yaxis = 1, Zaxis = 2, NumAxes = 3 };
static int axis = Xaxis;
static GLfloat theta[NumAxes] = {30.0f, 30.0f, 0.0f};
static GLint theta_param;

void init(void) {
  GLuint vao, buffer, program, loc;
  colorcube();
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
  glVertexAttribPointer(loc, 4, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  loc = (GLuint)glGetAttribLocation(program, "vColor");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 4, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(sizeof points));
  theta_param = glGetUniformLocation(program, "theta");
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0, 1.0, 1.0, 1.0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUniform3fv(theta_param, 1, theta);
  glDrawArrays(GL_TRIANGLES, 0, NUM_VERTICES);
  glutSwapBuffers();
}

void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'q' || key == 'Q' || key == 033) exit(EXIT_SUCCESS);
}

void mouse(int button, int state, int x, int y) {
  (void)x;
  (void)y;
  if (state != GLUT_DOWN) return;
  if (button == GLUT_LEFT_BUTTON) axis = Xaxis;
  if (button == GLUT_MIDDLE_BUTTON) axis = Yaxis;
  if (button == GLUT_RIGHT_BUTTON) axis = Zaxis;
}

void idle(void) {
  theta[axis] += 4.0f;
  if (theta[axis] > 360.0f) theta[axis] -= 360.0f;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(512, 512);
  glutCreateWindow("Color Cube");
  init_glew();
  init();
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMouseFunc(mouse);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
