/* The Mandelbrot set in a fragment shader, the courses' favourite loop: each fragment iterates
 * z ← z² + c from its place in the complex plane (a uniform centre and scale) until |z| > 2 or
 * the iteration limit, and colours itself by the count through a palette of sines. The arrow
 * keys pan; '+' zooms in. The window is the whole square quad. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "#version 130\n"
    "in vec2 vPosition;\n"
    "out vec2 position;\n"
    "void main() {\n"
    "  position = vPosition;\n"
    "  gl_Position = vec4(vPosition, 0.0, 1.0);\n"
    "}\n";
static const char* fragment_shader =
    "#version 130\n"
    "in vec2 position;\n"
    "uniform vec2 center;\n"
    "uniform float scale;\n"
    "uniform int limit;\n"
    "out vec4 frag;\n"
    "void main() {\n"
    "  vec2 c = center + position * scale;\n"
    "  vec2 z = vec2(0.0);\n"
    "  int n = 0;\n"
    "  for (; n < limit; ++n) {\n"
    "    if (dot(z, z) > 4.0) break;\n"
    "    z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;\n"
    "  }\n"
    "  if (n == limit) {\n"
    "    frag = vec4(0.0, 0.0, 0.0, 1.0);\n"
    "  } else {\n"
    "    float t = float(n) / float(limit);\n"
    "    frag = vec4(0.5 + 0.5 * sin(6.2831853 * (t + vec3(0.0, 0.33, 0.67)) * 3.0), 1.0);\n"
    "  }\n"
    "}\n";

static GLint center_at, scale_at;
static GLfloat center[2] = {-0.6f, 0.0f}, scale = 1.4f;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glUniform2fv(center_at, 1, center);
  glUniform1f(scale_at, scale);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == '+') scale *= 0.5f;
  if (key == 'q') exit(0);
  glutPostRedisplay();
}

static void special(int key, int x, int y) {
  (void)x;
  (void)y;
  if (key == GLUT_KEY_LEFT) center[0] -= 0.25f * scale;
  if (key == GLUT_KEY_RIGHT) center[0] += 0.25f * scale;
  if (key == GLUT_KEY_UP) center[1] += 0.25f * scale;
  if (key == GLUT_KEY_DOWN) center[1] -= 0.25f * scale;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  static const GLfloat square[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  GLuint program, vao, buffer, loc;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(400, 400);
  glutCreateWindow("Mandelbrot");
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
  center_at = glGetUniformLocation(program, "center");
  scale_at = glGetUniformLocation(program, "scale");
  glUniform1i(glGetUniformLocation(program, "limit"), 100);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutSpecialFunc(special);
  glutMainLoop();
  return 0;
}
