/* Instanced drawing: one cube drawn 64 times by one glDrawArraysInstanced, each instance placed
 * on an 8 × 8 grid by gl_InstanceID in the vertex shader and coloured by a per-instance
 * attribute (glVertexAttribDivisor(…, 1)), lit per vertex. Instancing is GL 3.1's (and
 * GL_ARB_draw_instanced's and GL_ARB_instanced_arrays'): on a context that reports less, GLEW
 * leaves its entry points null, so the program asks GLUT for them by name. GLSL 1.40. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"
#include "matrices.h"

#define NUM_VERTICES 36
#define INSTANCES 64

static const char* vertex_shader =
    "#version 140\n"
    "in vec3 vPosition;\n"
    "in vec3 vNormal;\n"
    "in vec3 vColor;  // per instance\n"
    "uniform mat4 Projection;\n"
    "uniform mat4 View;\n"
    "out vec3 color;\n"
    "void main() {\n"
    "  vec2 cell = vec2(gl_InstanceID % 8, gl_InstanceID / 8) - 3.5;\n"
    "  float turn = 0.3 * float(gl_InstanceID);\n"
    "  mat3 r = mat3(cos(turn), 0.0, -sin(turn), 0.0, 1.0, 0.0, sin(turn), 0.0, cos(turn));\n"
    "  vec3 p = r * vPosition * 0.2 + vec3(cell.x, 0.0, cell.y) * 0.6;\n"
    "  vec3 n = mat3(View) * (r * vNormal);\n"
    "  float d = max(dot(normalize(n), normalize(vec3(0.3, 1.0, 0.6))), 0.0);\n"
    "  color = vColor * (0.25 + 0.75 * d);\n"
    "  gl_Position = Projection * View * vec4(p, 1.0);\n"
    "}\n";
static const char* fragment_shader =
    "#version 140\n"
    "in vec3 color;\n"
    "out vec4 frag;\n"
    "void main() { frag = vec4(color, 1.0); }\n";

typedef void (*DrawArraysInstanced)(GLenum, GLint, GLsizei, GLsizei);
typedef void (*VertexAttribDivisor)(GLuint, GLuint);
static DrawArraysInstanced draw_arrays_instanced;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_arrays_instanced(GL_TRIANGLES, 0, NUM_VERTICES, INSTANCES);
  glutSwapBuffers();
}

/* The unit cube's 36 vertices and normals. */
static void cube(GLfloat positions[NUM_VERTICES][3], GLfloat normals[NUM_VERTICES][3]) {
  static const int faces[6][4] = {{1, 0, 3, 2}, {2, 3, 7, 6}, {3, 0, 4, 7},
                                  {6, 5, 1, 2}, {4, 5, 6, 7}, {5, 4, 0, 1}};
  static const GLfloat corners[8][3] = {{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1},   {1, -1, 1},
                                        {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}};
  static const GLfloat face_normals[6][3] = {{0, 0, 1},  {1, 0, 0},  {0, -1, 0},
                                             {0, 1, 0},  {0, 0, -1}, {-1, 0, 0}};
  static const int order[6] = {0, 1, 2, 0, 2, 3};
  int f, k, i, n = 0;
  for (f = 0; f < 6; ++f)
    for (k = 0; k < 6; ++k, ++n)
      for (i = 0; i < 3; ++i) {
        positions[n][i] = corners[faces[f][order[k]]][i];
        normals[n][i] = face_normals[f][i];
      }
}

int main(int argc, char** argv) {
  static GLfloat positions[NUM_VERTICES][3], normals[NUM_VERTICES][3], colors[INSTANCES][3];
  GLuint program, vao, buffers[3], loc;
  VertexAttribDivisor vertex_attrib_divisor;
  mat4 projection, view;
  int i;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("instancing");
  init_glew();
  draw_arrays_instanced = (DrawArraysInstanced)glutGetProcAddress("glDrawArraysInstanced");
  vertex_attrib_divisor = (VertexAttribDivisor)glutGetProcAddress("glVertexAttribDivisor");
  if (draw_arrays_instanced == NULL || vertex_attrib_divisor == NULL) {
    fprintf(stderr, "no instanced drawing\n");
    return 1;
  }
  cube(positions, normals);
  for (i = 0; i < INSTANCES; ++i) {
    colors[i][0] = 0.3f + 0.7f * (GLfloat)(i % 8) / 7.0f;
    colors[i][1] = 0.3f + 0.7f * (GLfloat)(i / 8) / 7.0f;
    colors[i][2] = 0.8f - 0.5f * (GLfloat)i / 63.0f;
  }
  program = InitShader(vertex_shader, fragment_shader);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(3, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof positions, positions, GL_STATIC_DRAW);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof normals, normals, GL_STATIC_DRAW);
  loc = (GLuint)glGetAttribLocation(program, "vNormal");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  glBindBuffer(GL_ARRAY_BUFFER, buffers[2]);
  glBufferData(GL_ARRAY_BUFFER, sizeof colors, colors, GL_STATIC_DRAW);
  loc = (GLuint)glGetAttribLocation(program, "vColor");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  vertex_attrib_divisor(loc, 1);
  projection = perspective(45.0f, 1.0f, 1.0f, 20.0f);
  view = multiply(translate(0.0f, 0.0f, -7.0f), multiply(rotate(0, 40.0f), rotate(1, 20.0f)));
  glUniformMatrix4fv(glGetUniformLocation(program, "Projection"), 1, GL_FALSE, projection.m);
  glUniformMatrix4fv(glGetUniformLocation(program, "View"), 1, GL_FALSE, view.m);
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
