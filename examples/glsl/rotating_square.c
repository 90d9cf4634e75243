/* The rotating square with shaders (000, "Double Buffering" and "Idle Callback", and "Uniform
 * Variable Example"): the square's four corners in a buffer, turned in the vertex shader by
 * the angle the application sends as the uniform `theta` (glUniform1f in the display
 * callback); the idle callback steps the angle and posts a redisplay, the double-buffered
 * window swaps. The left button starts the rotation, the middle one stops it, the right one
 * ends the program. The angle moves by steps, not by time, so every run draws the same
 * frames. */
#include <GL/glew.h>
#include <GL/glut.h>
#include <stdlib.h>

#include "init_shader.h"

static const char* vertex_shader =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "in vec4 vColor;\n"
    "out vec4 color;\n"
    "uniform float theta;  // in degrees\n"
    "void main()\n"
    "{\n"
    "  float angle = radians(theta);\n"
    "  float c = cos(angle), s = sin(angle);\n"
    "  gl_Position = vec4(c * vPosition.x - s * vPosition.y,\n"
    "                     s * vPosition.x + c * vPosition.y, 0.0, 1.0);\n"
    "  color = vColor;\n"
    "}\n";

static const char* fragment_shader =
    "#version 130\n"
    "in vec4 color;\n"
    "void main()\n"
    "{\n"
    "  gl_FragColor = color;\n"
    "}\n";

static GLfloat t = 0.0;        /* the angle, in degrees */
static const GLfloat dt = 5.0; /* its step a frame */
static GLint theta_param;

void init(void) {
  static const GLfloat points[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  static const GLfloat colors[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  GLuint vao, buffer, program, loc;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  /* The positions, then the colours, in one buffer (glBufferSubData). */
  glBufferData(GL_ARRAY_BUFFER, sizeof points + sizeof colors, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof points, points);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof points, sizeof colors, colors);
  program = InitShader(vertex_shader, fragment_shader);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 2, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  loc = (GLuint)glGetAttribLocation(program, "vColor");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(sizeof points));
  theta_param = glGetUniformLocation(program, "theta");
  glClearColor(0.0, 0.0, 0.0, 1.0);
}

void mydisplay(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glUniform1f(theta_param, t);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glutSwapBuffers();
}

void myidle(void) {
  t += dt;
  if (t >= 360.0) t -= 360.0;
  glutPostRedisplay();
}

void mymouse(int btn, int state, int x, int y) {
  (void)x;
  (void)y;
  if (btn == GLUT_LEFT_BUTTON && state == GLUT_DOWN) glutIdleFunc(myidle);
  if (btn == GLUT_MIDDLE_BUTTON && state == GLUT_DOWN) glutIdleFunc(NULL);
  if (btn == GLUT_RIGHT_BUTTON && state == GLUT_DOWN) exit(0);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(500, 500);
  glutCreateWindow("rotating square");
  init_glew();
  init();
  glutDisplayFunc(mydisplay);
  glutIdleFunc(myidle);
  glutMouseFunc(mymouse);
  glutMainLoop();
  return 0;
}
