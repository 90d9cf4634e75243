/* A light map: two textures in one fragment shader: a base image (a brick-like pattern, repeated, trilinear
 * from mipmaps made by glGenerateMipmapEXT) on unit 0 and a light map (a soft spot, clamped) on
 * unit 1, multiplied, each with texture coordinates of its own (gl_MultiTexCoord0 and 1), on a
 * floor seen in perspective. */
#include <GL/glew.h>
#include <GL/freeglut.h>
#include <math.h>

#include "init_shader.h"

static const char* vertex_shader =
    "void main() {\n"
    "  gl_TexCoord[0] = gl_MultiTexCoord0;\n"
    "  gl_TexCoord[1] = gl_MultiTexCoord1;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "uniform sampler2D base;\n"
    "uniform sampler2D lightMap;\n"
    "void main() {\n"
    "  vec3 b = texture2D(base, gl_TexCoord[0].st).rgb;\n"
    "  vec3 l = texture2D(lightMap, gl_TexCoord[1].st).rgb;\n"
    "  gl_FragColor = vec4(b * (0.2 + 1.2 * l), 1.0);\n"
    "}\n";

static void make_textures(void) {
  static GLubyte base[64][64][3], light[32][32][3];
  GLuint names[2];
  int i, j;
  for (i = 0; i < 64; ++i)
    for (j = 0; j < 64; ++j) {
      const int mortar = (i % 16) < 2 || ((j + ((i / 16) % 2) * 16) % 32) < 2;
      base[i][j][0] = mortar ? 200 : (GLubyte)(150 + (i * 7 + j * 3) % 40);
      base[i][j][1] = mortar ? 200 : 60;
      base[i][j][2] = mortar ? 190 : 40;
    }
  for (i = 0; i < 32; ++i)
    for (j = 0; j < 32; ++j) {
      const double u = (j - 15.5) / 16.0, v = (i - 15.5) / 16.0;
      const double k = exp(-3.0 * (u * u + v * v));
      light[i][j][0] = (GLubyte)(255.0 * k);
      light[i][j][1] = (GLubyte)(240.0 * k);
      light[i][j][2] = (GLubyte)(200.0 * k);
    }
  glGenTextures(2, names);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, base);
  glGenerateMipmapEXT(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, light);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glActiveTexture(GL_TEXTURE0);
}

static void corner(GLfloat x, GLfloat z, GLfloat s, GLfloat t) {
  glMultiTexCoord2f(GL_TEXTURE0, s * 6.0f, t * 6.0f);
  glMultiTexCoord2f(GL_TEXTURE1, s, t);
  glVertex3f(x, 0.0f, z);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 1.6, 3.2, 0.0, 0.0, -0.5, 0.0, 1.0, 0.0);
  glBegin(GL_QUADS);
  corner(-2.0f, 2.0f, 0.0f, 0.0f);
  corner(2.0f, 2.0f, 1.0f, 0.0f);
  corner(2.0f, -2.0f, 1.0f, 1.0f);
  corner(-2.0f, -2.0f, 0.0f, 1.0f);
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint program;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("light map");
  init_glew();
  make_textures();
  program = InitShader(vertex_shader, fragment_shader);
  glUniform1i(glGetUniformLocation(program, "base"), 0);
  glUniform1i(glGetUniformLocation(program, "lightMap"), 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 0.5, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
