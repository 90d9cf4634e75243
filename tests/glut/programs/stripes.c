/* Antialiased procedural stripes and dots: the fragment shader draws stripes along one texture
 * coordinate and a grid of dots, each edge softened over one pixel by smoothstep across
 * fwidth() — the derivatives GPUs take over 2×2 quads — so the pattern stays smooth as the
 * square recedes in perspective. GLSL 1.30. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "#version 130\n"
    "in vec2 vPosition;\n"
    "uniform mat4 mvp;\n"
    "out vec2 uv;\n"
    "void main() {\n"
    "  uv = vPosition * 0.5 + 0.5;\n"
    "  gl_Position = mvp * vec4(vPosition.x, 0.0, -vPosition.y, 1.0);\n"
    "}\n";
static const char* fragment_shader =
    "#version 130\n"
    "in vec2 uv;\n"
    "out vec4 frag;\n"
    "void main() {\n"
    "  // Stripes: 12 across, half their period wide.\n"
    "  float s = fract(uv.x * 12.0);\n"
    "  float w = fwidth(uv.x * 12.0);\n"
    "  float stripe = smoothstep(0.5 - w, 0.5 + w, s) - smoothstep(1.0 - w, 1.0, s);\n"
    "  // Dots: a disc in each cell of an 8 × 8 grid.\n"
    "  vec2 cell = fract(uv * 8.0) - 0.5;\n"
    "  float r = length(cell);\n"
    "  float rw = fwidth(r);\n"
    "  float dot_ = 1.0 - smoothstep(0.3 - rw, 0.3 + rw, r);\n"
    "  vec3 c = mix(vec3(0.95, 0.9, 0.8), vec3(0.2, 0.4, 0.7), stripe);\n"
    "  c = mix(c, vec3(0.9, 0.3, 0.2), dot_);\n"
    "  frag = vec4(c, 1.0);\n"
    "}\n";

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  static const GLfloat square[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  GLuint program, vao, buffer, loc;
  GLfloat m[16];
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("stripes");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof square, square, GL_STATIC_DRAW);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 2, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  /* The projection and view, made by GL's own matrix stack and read back. */
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluPerspective(50.0, 1.0, 0.3, 20.0);
  gluLookAt(0.0, 0.8, 1.6, 0.0, 0.0, -0.3, 0.0, 1.0, 0.0);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  glLoadIdentity();
  glUniformMatrix4fv(glGetUniformLocation(program, "mvp"), 1, GL_FALSE, m);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
