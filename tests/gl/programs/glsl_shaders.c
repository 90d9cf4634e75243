/* GLSL programs through the GL 2.0–3.0 API, in four cells: the texts' first shader program (a
 * vertex array of positions in a buffer, a vertex array object, a pass-through vertex shader
 * and a constant red fragment shader); colours interpolated from a second attribute, moved
 * by a uniform; a procedural pattern from gl_FragCoord with a loop, a function and discard;
 * and a GLSL 1.10 shader reading the fixed-function state (ftransform, gl_Color, gl_NormalMatrix,
 * gl_LightSource[0]) under glBegin/glEnd. What the program prints (compile and link status,
 * locations, the errors of bad calls) is compared too. */
#include "shaders.h"
#include "window.h"

static GLuint simple, colored, pattern, fixed;
static GLuint vao[2], buffers[2];

static const char* simple_vs =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "void main() { gl_Position = vPosition; }\n";
static const char* simple_fs =
    "#version 130\n"
    "void main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n";

static const char* colored_vs =
    "#version 130\n"
    "in vec2 position;\n"
    "in vec3 color;\n"
    "uniform vec2 offset;\n"
    "out vec3 v_color;\n"
    "void main() { v_color = color; gl_Position = vec4(position + offset, 0.0, 1.0); }\n";
static const char* colored_fs =
    "#version 130\n"
    "in vec3 v_color;\n"
    "out vec4 frag;\n"
    "void main() { frag = vec4(v_color, 1.0); }\n";

static const char* pattern_vs =
    "#version 130\n"
    "in vec2 position;\n"
    "void main() { gl_Position = vec4(position, 0.0, 1.0); }\n";
static const char* pattern_fs =
    "#version 130\n"
    "uniform float cells;\n"
    "uniform vec4 colors[2];\n"
    "int parity(vec2 p) {\n"
    "  int sum = 0;\n"
    "  for (int i = 0; i < 2; ++i) sum += int(floor(p[i] / cells));\n"
    "  return sum - 2 * (sum / 2);\n"
    "}\n"
    "void main() {\n"
    "  vec2 p = gl_FragCoord.xy;\n"
    "  if (length(p - vec2(100.0, 260.0)) < 30.0) discard;\n"
    "  gl_FragColor = colors[parity(p)];\n"
    "}\n";

static const char* fixed_vs =
    "void main() {\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 l = normalize(gl_LightSource[0].position.xyz);\n"
    "  float d = max(dot(n, l), 0.0);\n"
    "  gl_FrontColor = vec4(gl_Color.rgb * d, gl_Color.a);\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fixed_fs = "void main() { gl_FragColor = gl_Color; }\n";

void init(void) {
  static const GLfloat triangle[] = {-0.8f, -0.8f, 0.8f, -0.8f, 0.0f, 0.8f};
  static const GLfloat interleaved[] = {-0.9f, -0.9f, 1, 0, 0, 0.9f, -0.9f, 0, 1, 0, 0, 0.9f, 0, 0, 1};
  GLint loc;
  simple = program(simple_vs, simple_fs);
  colored = program(colored_vs, colored_fs);
  pattern = program(pattern_vs, pattern_fs);
  fixed = program(fixed_vs, fixed_fs);

  glGenVertexArrays(2, vao);
  glGenBuffers(2, buffers);
  glBindVertexArray(vao[0]);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof triangle, triangle, GL_STATIC_DRAW);
  loc = glGetAttribLocation(simple, "vPosition");
  printf("vPosition: %d\n", loc >= 0);
  glEnableVertexAttribArray((GLuint)loc);
  glVertexAttribPointer((GLuint)loc, 2, GL_FLOAT, GL_FALSE, 0, 0);

  glBindVertexArray(vao[1]);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof interleaved, interleaved, GL_STATIC_DRAW);
  glBindAttribLocation(colored, 3, "color");
  glBindAttribLocation(colored, 5, "position");
  glLinkProgram(colored);
  printf("color: %d position: %d\n", glGetAttribLocation(colored, "color"),
         glGetAttribLocation(colored, "position"));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), (void*)(2 * sizeof(GLfloat)));
  glEnableVertexAttribArray(5);
  glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(GLfloat), 0);
  glBindVertexArray(0);

  printf("offset: %d missing: %d gl_: %d\n", glGetUniformLocation(colored, "offset") >= 0,
         glGetUniformLocation(colored, "missing"), glGetUniformLocation(colored, "gl_ModelViewMatrix"));
  print_errors("after setup");
  glUseProgram(colored);
  glUniform1i(glGetUniformLocation(colored, "offset"), 1); /* wrong type: INVALID_OPERATION */
  glUniform3f(glGetUniformLocation(colored, "offset"), 1, 2, 3); /* wrong size: INVALID_OPERATION */
  glUniform2f(-1, 1, 2); /* location -1: ignored */
  glUseProgram(12345); /* INVALID_VALUE */
  print_errors("bad calls");
  glUseProgram(0);
}

static void cell(int k) {
  glViewport((k % 2) * 200, (k / 2) * 200, 200, 200);
}

void display(void) {
  const GLfloat colors[8] = {0.9f, 0.8f, 0.2f, 1, 0.1f, 0.2f, 0.5f, 1};
  GLfloat light[4] = {1, 1, 2, 0};
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  cell(0);
  glUseProgram(simple);
  glBindVertexArray(vao[0]);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  cell(1);
  glUseProgram(colored);
  glUniform2f(glGetUniformLocation(colored, "offset"), 0.05f, 0.1f);
  glBindVertexArray(vao[1]);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  cell(2);
  glUseProgram(pattern);
  glUniform1f(glGetUniformLocation(pattern, "cells"), 16);
  glUniform4fv(glGetUniformLocation(pattern, "colors"), 2, colors);
  glBindVertexArray(vao[0]);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);

  cell(3);
  glUseProgram(fixed);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glRotatef(30, 0, 0, 1);
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.9f, 0.4f);
  glNormal3f(0, 0, 1);
  glVertex2f(-0.6f, -0.6f);
  glNormal3f(1, 0, 0.3f);
  glVertex2f(0.6f, -0.6f);
  glColor3f(0.9f, 0.3f, 0.7f);
  glNormal3f(0, 1, 1);
  glVertex2f(0.6f, 0.6f);
  glNormal3f(-1, -1, 1);
  glVertex2f(-0.6f, 0.6f);
  glEnd();
  glUseProgram(0);
  print_errors("display");
}

int main(int argc, char** argv) {
  struct window w = {400, 400, 24, 8, 0};
  return run_window(argc, argv, w, init, display);
}
