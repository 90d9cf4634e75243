/* Environment mapping with a cube map: six faces made by the program (each a checkerboard in a
 * colour of its own), and the teapot reflecting them — the vertex shader computes the
 * reflection of the eye's ray about the normal in eye space, and the fragment shader looks it
 * up with textureCube, mixed with a little of the surface's own colour. GLSL 1.10. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

#define FACE 64

static const char* vertex_shader =
    "varying vec3 reflected;\n"
    "varying float facing;\n"
    "void main() {\n"
    "  vec3 ecPos = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 i = normalize(ecPos);\n"
    "  reflected = reflect(i, n);\n"
    "  facing = max(dot(-i, n), 0.0);\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "uniform samplerCube environment;\n"
    "varying vec3 reflected;\n"
    "varying float facing;\n"
    "void main() {\n"
    "  vec3 env = textureCube(environment, reflected).rgb;\n"
    "  gl_FragColor = vec4(mix(vec3(0.1, 0.1, 0.12), env, 0.3 + 0.6 * facing), 1.0);\n"
    "}\n";

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.1f, -4.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-40.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(1.1);
  glutSwapBuffers();
}

static void make_cube_map(void) {
  static const GLubyte colors[6][3] = {{230, 60, 60}, {60, 200, 60}, {60, 90, 230},
                                       {230, 220, 60}, {60, 210, 220}, {210, 70, 210}};
  static GLubyte texels[FACE][FACE][3];
  int f, i, j, k;
  for (f = 0; f < 6; ++f) {
    for (i = 0; i < FACE; ++i)
      for (j = 0; j < FACE; ++j) {
        const int dark = ((i / 8) + (j / 8)) % 2;
        for (k = 0; k < 3; ++k) texels[i][j][k] = dark ? (GLubyte)(colors[f][k] / 3) : colors[f][k];
      }
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGB, FACE, FACE, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, texels);
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

int main(int argc, char** argv) {
  GLuint program, texture;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("environment mapping");
  init_glew();
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  make_cube_map();
  program = InitShader(vertex_shader, fragment_shader);
  glUniform1i(glGetUniformLocation(program, "environment"), 0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
