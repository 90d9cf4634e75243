/* Instanced and indexed draws of GLSL programs, from a vertex array object's buffers: a grid of
 * quads drawn once with per-instance offsets and colours (glVertexAttribDivisor 1 and 2,
 * gl_InstanceID); indexed instances (glDrawElementsInstanced); triangle strips cut by the
 * primitive restart index, in unsigned short and unsigned byte indices; the same indices moved
 * to other vertices by a base vertex; colours from gl_VertexID; points sized by gl_PointSize and
 * rounded by gl_PointCoord; and fixed-function point sprites textured by GL_COORD_REPLACE. (The
 * sprites keep GL_POINT_SPRITE_COORD_ORIGIN's GL_UPPER_LEFT: Mesa's window-system framebuffer
 * leaves t running down from the top at GL_LOWER_LEFT too, against GL 2.0 §3.3.1;
 * framebuffer_objects_test.cpp holds Facet to the spec.) */
#include "shaders.h"
#include "window.h"

static GLuint vao, buffers[3], grid_program, strip_program, point_program, sprite_texture;

static const char* grid_vs =
    "#version 140\n"
    "in vec2 corner;\n"
    "in vec2 offset;\n"
    "in vec3 tint;\n"
    "in float shade;\n"
    "out vec3 color;\n"
    "void main() {\n"
    "  float s = 1.0 - 0.05 * float(gl_InstanceID);\n"
    "  color = tint * shade;\n"
    "  gl_Position = vec4(corner * 0.1 * s + offset, 0.0, 1.0);\n"
    "}\n";
static const char* grid_fs =
    "#version 140\n"
    "in vec3 color;\n"
    "out vec4 frag;\n"
    "void main() { frag = vec4(color, 1.0); }\n";

static const char* strip_vs =
    "#version 140\n"
    "in vec2 corner;\n"
    "flat out vec3 color;\n"
    "uniform vec2 move;\n"
    "void main() {\n"
    "  int id = gl_VertexID + 7 * gl_InstanceID;\n"
    "  color = vec3(float(id % 3) * 0.5, float(id % 5) * 0.25, float(id % 7) / 6.0);\n"
    "  gl_Position = vec4(corner + move + vec2(0.15 * float(gl_InstanceID), 0.0), 0.0, 1.0);\n"
    "}\n";
static const char* strip_fs =
    "#version 140\n"
    "flat in vec3 color;\n"
    "out vec4 frag;\n"
    "void main() { frag = vec4(color, 1.0); }\n";

static const char* point_vs =
    "#version 140\n"
    "in vec2 corner;\n"
    "void main() {\n"
    "  gl_PointSize = 2.0 + float(gl_VertexID);\n"
    "  gl_Position = vec4(corner.x * 0.9, -0.6 + 0.1 * corner.y, 0.0, 1.0);\n"
    "}\n";
static const char* point_fs =
    "#version 140\n"
    "out vec4 frag;\n"
    "void main() {\n"
    "  vec2 d = gl_PointCoord - vec2(0.5);\n"
    "  if (dot(d, d) > 0.25) discard;\n"
    "  frag = vec4(gl_PointCoord, 1.0 - gl_PointCoord.x, 1.0);\n"
    "}\n";

/* A program whose inputs are at locations 0, 1, ... in the order `inputs` names them. */
static GLuint bound_program(const char* vs, const char* fs, const char* const* inputs, int n) {
  GLuint p = glCreateProgram();
  GLint ok = 0;
  int i;
  glAttachShader(p, shader(GL_VERTEX_SHADER, vs));
  glAttachShader(p, shader(GL_FRAGMENT_SHADER, fs));
  for (i = 0; i < n; ++i) glBindAttribLocation(p, (GLuint)i, inputs[i]);
  glLinkProgram(p);
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  printf("link: %d\n", ok);
  return p;
}

void init(void) {
  static const char* const grid_inputs[] = {"corner", "offset", "tint", "shade"};
  static const GLfloat corners[] = {
      -1, -1, 1, -1, -1, 1, 1, 1,                                   /* a quad, as a strip */
      -0.9f, 0.1f, -0.8f, 0.3f, -0.7f, 0.1f, -0.6f, 0.3f, -0.5f, 0.1f, /* strip 1 */
      -0.4f, 0.1f, -0.3f, 0.3f, -0.2f, 0.1f, -0.1f, 0.35f,             /* strip 2 */
      -0.9f, -0.3f, -0.8f, -0.1f, -0.7f, -0.3f, -0.6f, -0.1f, -0.5f, -0.3f,
      -0.4f, -0.3f, -0.3f, -0.1f, -0.2f, -0.3f, -0.1f, -0.05f};
  GLfloat instances[12 * 4];
  static GLubyte tints[6 * 3];
  static GLfloat shades[12];
  GLubyte texels[8 * 8 * 4];
  int i;
  for (i = 0; i < 12; ++i) {
    instances[4 * i] = 0.2f + 0.2f * (float)(i % 4);
    instances[4 * i + 1] = 0.25f + 0.22f * (float)(i / 4);
    shades[i] = 0.5f + 0.04f * (float)i;
  }
  for (i = 0; i < 6; ++i) {
    tints[3 * i] = (GLubyte)(255 - 40 * i);
    tints[3 * i + 1] = (GLubyte)(40 * i);
    tints[3 * i + 2] = (GLubyte)(120 + 20 * i);
  }
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(3, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, 0);
  glEnableVertexAttribArray(0);
  /* Per instance: offsets (stride 16) and shades from one buffer, tints every two instances. */
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof instances + sizeof shades, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof instances, instances);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof instances, sizeof shades, shades);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 16, 0);
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, (const void*)sizeof instances);
  glVertexAttribDivisor(3, 1);
  glEnableVertexAttribArray(3);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[2]);
  glBufferData(GL_ARRAY_BUFFER, sizeof tints, tints, GL_STATIC_DRAW);
  glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, 0);
  glVertexAttribDivisor(2, 2);
  glEnableVertexAttribArray(2);
  glBindVertexArray(0);

  grid_program = bound_program(grid_vs, grid_fs, grid_inputs, 4);
  strip_program = bound_program(strip_vs, strip_fs, grid_inputs, 1);
  point_program = bound_program(point_vs, point_fs, grid_inputs, 1);

  for (i = 0; i < 64; ++i) {
    texels[4 * i] = (GLubyte)(i % 8 * 32);
    texels[4 * i + 1] = (GLubyte)(i / 8 * 32);
    texels[4 * i + 2] = (GLubyte)((i % 8 + i / 8) % 2 * 255);
    texels[4 * i + 3] = 255;
  }
  glGenTextures(1, &sprite_texture);
  glBindTexture(GL_TEXTURE_2D, sprite_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  print_errors("init");
}

void display(void) {
  static const GLushort strips[] = {4, 5, 6, 7, 8, 0xFFFF, 9, 10, 11, 12};
  static const GLubyte byte_strips[] = {4, 5, 6, 255, 7, 8, 9, 10, 255, 11, 12};
  static const GLushort triangles[] = {0, 1, 2, 1, 3, 2};
  GLint value = 0;
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindVertexArray(vao);

  glUseProgram(grid_program);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, 12);
  print_errors("instanced arrays");
  glDrawElementsInstanced(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, triangles, 3);
  print_errors("instanced elements");

  glUseProgram(strip_program);
  glEnable(GL_PRIMITIVE_RESTART);
  glPrimitiveRestartIndex(0xFFFF);
  glGetIntegerv(GL_PRIMITIVE_RESTART_INDEX, &value);
  printf("restart index: %d\n", value);
  glUniform2f(glGetUniformLocation(strip_program, "move"), 0, 0);
  glDrawElements(GL_TRIANGLE_STRIP, 10, GL_UNSIGNED_SHORT, strips);
  glPrimitiveRestartIndex(255);
  glUniform2f(glGetUniformLocation(strip_program, "move"), 0, -0.5f);
  glDrawElementsInstanced(GL_TRIANGLE_STRIP, 11, GL_UNSIGNED_BYTE, byte_strips, 2);
  glDisable(GL_PRIMITIVE_RESTART);
  /* The first strip's indices, moved to the second row's vertices. */
  glUniform2f(glGetUniformLocation(strip_program, "move"), 1.0f, 0.4f);
  glDrawElementsBaseVertex(GL_TRIANGLE_STRIP, 5, GL_UNSIGNED_SHORT, strips, 9);
  glUniform2f(glGetUniformLocation(strip_program, "move"), 1.0f, 0.9f);
  glDrawArrays(GL_TRIANGLE_STRIP, 13, 5);
  print_errors("strips");

  glUseProgram(point_program);
  glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
  glDrawArrays(GL_POINTS, 4, 9);
  glDrawArrays(GL_POINTS, 13, 9);
  glDisable(GL_VERTEX_PROGRAM_POINT_SIZE);
  glUseProgram(0);
  glBindVertexArray(0);
  print_errors("program points");

  /* Fixed-function point sprites, 24 pixels, the texture across each. */
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_POINT_SPRITE);
  glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &value);
  printf("coord replace: %d\n", value);
  glPointSize(24);
  glBegin(GL_POINTS);
  glVertex2f(0.3f, -0.85f);
  glVertex2f(0.6f, -0.85f);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(0.85f, -0.85f);
  glEnd();
  glDisable(GL_POINT_SPRITE);
  glDisable(GL_TEXTURE_2D);
  print_errors("display");
}

int main(int argc, char** argv) {
  struct window w = {320, 240, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
