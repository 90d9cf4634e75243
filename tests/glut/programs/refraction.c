/* Refraction and reflection with a Fresnel term: the sphere's vertex shader computes, in eye
 * space, the reflected ray and the refracted one (refract() at a ratio of 1/1.3), and a
 * Fresnel weight by Schlick's approximation; the fragment shader looks both up in a cube map
 * made by the program and mixes them by the weight. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

#define FACE 32

static const char* vertex_shader =
    "#version 120\n"
    "const float Eta = 1.0 / 1.3;\n"
    "const float F0 = ((1.0 - 1.3) * (1.0 - 1.3)) / ((1.0 + 1.3) * (1.0 + 1.3));\n"
    "varying vec3 Reflect;\n"
    "varying vec3 Refract;\n"
    "varying float Ratio;\n"
    "void main() {\n"
    "  vec4 ecPosition = gl_ModelViewMatrix * gl_Vertex;\n"
    "  vec3 i = normalize(ecPosition.xyz);\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  Ratio = F0 + (1.0 - F0) * pow(1.0 - dot(-i, n), 5.0);\n"
    "  Refract = refract(i, n, Eta);\n"
    "  Reflect = reflect(i, n);\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "#version 120\n"
    "uniform samplerCube Cubemap;\n"
    "varying vec3 Reflect;\n"
    "varying vec3 Refract;\n"
    "varying float Ratio;\n"
    "void main() {\n"
    "  vec3 refractColor = textureCube(Cubemap, Refract).rgb;\n"
    "  vec3 reflectColor = textureCube(Cubemap, Reflect).rgb;\n"
    "  gl_FragColor = vec4(mix(refractColor, reflectColor, Ratio), 1.0);\n"
    "}\n";

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.5f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidSphere(1.1, 48, 32);
  glutSwapBuffers();
}

static void make_cube_map(void) {
  static GLubyte texels[FACE][FACE][3];
  int f, i, j;
  for (f = 0; f < 6; ++f) {
    for (i = 0; i < FACE; ++i)
      for (j = 0; j < FACE; ++j) {
        /* Stripes of a colour of the face's own across a gradient. */
        const int stripe = ((i + j) / 4) % 2;
        texels[i][j][0] = (GLubyte)(stripe ? 40 * f + 30 : 255 - 8 * i);
        texels[i][j][1] = (GLubyte)(stripe ? 200 - 30 * f : 8 * j);
        texels[i][j][2] = (GLubyte)(stripe ? 90 : 120 + 4 * i);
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
  glutCreateWindow("refraction");
  init_glew();
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  make_cube_map();
  program = InitShader(vertex_shader, fragment_shader);
  glUniform1i(glGetUniformLocation(program, "Cubemap"), 0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
