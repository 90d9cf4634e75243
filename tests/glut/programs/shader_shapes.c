/* GLUT's shapes fed to a GLSL program's own attributes (glutSetVertexAttribCoord3,
 * glutSetVertexAttribNormal, glutSetVertexAttribTexCoord2: freeglut's GL 2.0 path, each array
 * in a buffer object of its own), in four viewports: a solid sphere and cube shaded by their
 * normals, the solid teapot by its texture coordinates, a wire torus. The program's own
 * vertex array and buffer bindings are printed after (freeglut leaves the array and element
 * buffer bindings 0). GLEW loads GL's entry points, as the texts' programs do. */
#include <GL/glew.h>
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

static const char* vertex_shader =
    "#version 130\n"
    "in vec3 coord;\n"
    "in vec3 normal;\n"
    "in vec2 texcoord;\n"
    "uniform mat4 mvp;\n"
    "uniform int mode;  // 0: by normal, 1: by texture coordinate\n"
    "out vec3 color;\n"
    "void main() {\n"
    "  vec2 c = floor(texcoord * 4.0);\n"
    "  float checker = mod(c.x + c.y, 2.0);\n"
    "  color = mode == 0 ? 0.5 + 0.5 * normalize(normal) : vec3(0.9, 0.3 + 0.6 * checker, 0.2);\n"
    "  gl_Position = mvp * vec4(coord, 1.0);\n"
    "}\n";
static const char* fragment_shader =
    "#version 130\n"
    "in vec3 color;\n"
    "out vec4 frag;\n"
    "void main() { frag = vec4(color, 1.0); }\n";

static GLuint program;
static GLint mvp_at, mode_at;

static GLuint compile(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  GLint ok = 0;
  glShaderSource(s, 1, &source, NULL);
  glCompileShader(s);
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    fprintf(stderr, "shader did not compile\n");
    exit(1);
  }
  return s;
}

/* A column-major projection × rotation about y by `degrees`, then x by 25°, 4 units away. */
static void set_mvp(float degrees) {
  const float pi = 3.14159265f;
  const float a = degrees * pi / 180.0f, b = 25.0f * pi / 180.0f;
  const float ca = cosf(a), sa = sinf(a), cb = cosf(b), sb = sinf(b);
  /* The model view R_x(b) · R_y(a), translated by −4 in z. */
  const float mv[16] = {ca, sb * sa, -cb * sa, 0, 0, cb, sb, 0, sa, -sb * ca, cb * ca, 0,
                        0,  0,       -4,       1};
  const float f = 1.0f / tanf(30.0f * pi / 180.0f), n = 1.0f, fa = 10.0f;
  const float p[16] = {f, 0, 0, 0, 0, f, 0, 0, 0, 0, (fa + n) / (n - fa), -1,
                       0, 0, 2 * fa * n / (n - fa), 0};
  float m[16];
  int r, c, k;
  for (c = 0; c < 4; ++c)
    for (r = 0; r < 4; ++r) {
      float s = 0;
      for (k = 0; k < 4; ++k) s += p[4 * k + r] * mv[4 * c + k];
      m[4 * c + r] = s;
    }
  glUniformMatrix4fv(mvp_at, 1, GL_FALSE, m);
}

static void display(void) {
  GLint array_buffer = -1, element_buffer = -1, vertex_array = -1;
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(program);
  glUniform1i(mode_at, 0);
  glViewport(0, 200, 200, 200);
  set_mvp(30);
  glutSolidSphere(1.2, 20, 14);
  glViewport(200, 200, 200, 200);
  set_mvp(40);
  glutSolidCube(1.6);
  glViewport(0, 0, 200, 200);
  glUniform1i(mode_at, 1);
  set_mvp(20);
  glutSolidTeapot(0.9);
  glViewport(200, 0, 200, 200);
  glUniform1i(mode_at, 0);
  set_mvp(50);
  glutWireTorus(0.35, 0.9, 10, 18);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer);
  glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &element_buffer);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array);
  printf("after: array buffer %d, element buffer %d, vertex array %d\n", array_buffer,
         element_buffer, vertex_array);
  printf("error: 0x%x\n", glGetError());
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint vao;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("shader shapes");
  if (glewInit() != GLEW_OK) {
    fprintf(stderr, "glewInit failed\n");
    return 1;
  }
  program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, vertex_shader));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment_shader));
  glLinkProgram(program);
  mvp_at = glGetUniformLocation(program, "mvp");
  mode_at = glGetUniformLocation(program, "mode");
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glutSetVertexAttribCoord3(glGetAttribLocation(program, "coord"));
  glutSetVertexAttribNormal(glGetAttribLocation(program, "normal"));
  glutSetVertexAttribTexCoord2(glGetAttribLocation(program, "texcoord"));
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
