/* Normal mapping: a square whose normals come from a texture (a normal map of hemispherical
 * bumps, built by the program and stored as colours n · ½ + ½), lit per fragment in tangent
 * space — the vertex shader carries the light and eye vectors into the frame of the tangent
 * (a generic attribute given with glVertexAttrib3f between glBegin and glEnd), the bitangent
 * and the normal; the fragment shader decodes the texel's normal and lights it (Blinn–Phong).
 * The square is turned away a little so the bumps catch the light from the side. */
#include <GL/glew.h>
#include <GL/freeglut.h>
#include <math.h>

#include "init_shader.h"

#define MAP 128

static const char* vertex_shader =
    "#version 120\n"
    "attribute vec3 tangent;\n"
    "uniform vec3 LightPosition;\n"
    "varying vec3 lightDir;\n"
    "varying vec3 eyeDir;\n"
    "void main() {\n"
    "  vec3 ecPos = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 t = normalize(gl_NormalMatrix * tangent);\n"
    "  vec3 b = cross(n, t);\n"
    "  vec3 l = LightPosition - ecPos;\n"
    "  lightDir = vec3(dot(l, t), dot(l, b), dot(l, n));\n"
    "  vec3 e = -ecPos;\n"
    "  eyeDir = vec3(dot(e, t), dot(e, b), dot(e, n));\n"
    "  gl_TexCoord[0] = gl_MultiTexCoord0;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "#version 120\n"
    "uniform sampler2D normalMap;\n"
    "uniform vec3 BaseColor;\n"
    "varying vec3 lightDir;\n"
    "varying vec3 eyeDir;\n"
    "void main() {\n"
    "  vec3 n = normalize(texture2D(normalMap, gl_TexCoord[0].st).rgb * 2.0 - 1.0);\n"
    "  vec3 l = normalize(lightDir);\n"
    "  vec3 h = normalize(l + normalize(eyeDir));\n"
    "  float diffuse = max(dot(n, l), 0.0);\n"
    "  float spec = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), 24.0) : 0.0;\n"
    "  gl_FragColor = vec4(BaseColor * (0.15 + 0.85 * diffuse) + 0.4 * spec, 1.0);\n"
    "}\n";

static GLint tangent_at;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.2f);
  glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertexAttrib3f((GLuint)tangent_at, 1.0f, 0.0f, 0.0f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(-1.0f, -1.0f);
  glTexCoord2f(2.0f, 0.0f);
  glVertex2f(1.0f, -1.0f);
  glTexCoord2f(2.0f, 2.0f);
  glVertex2f(1.0f, 1.0f);
  glTexCoord2f(0.0f, 2.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  glutSwapBuffers();
}

/* Bumps: a hemisphere of radius 0.4 (of a cell) in each of 4 × 4 cells, flat between. */
static void make_normal_map(void) {
  static GLubyte texels[MAP][MAP][3];
  int i, j;
  for (i = 0; i < MAP; ++i)
    for (j = 0; j < MAP; ++j) {
      const double u = fmod(j * 4.0 / MAP, 1.0) - 0.5, v = fmod(i * 4.0 / MAP, 1.0) - 0.5;
      const double r2 = u * u + v * v;
      double n[3] = {0.0, 0.0, 1.0};
      int k;
      if (r2 < 0.16) {
        const double h = sqrt(0.16 - r2);
        const double len = sqrt(r2 + h * h);
        n[0] = u / len;
        n[1] = v / len;
        n[2] = h / len;
      }
      for (k = 0; k < 3; ++k) texels[i][j][k] = (GLubyte)floor((n[k] * 0.5 + 0.5) * 255.0 + 0.5);
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, MAP, MAP, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

int main(int argc, char** argv) {
  GLuint program, texture;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("normal mapping");
  init_glew();
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  make_normal_map();
  program = InitShader(vertex_shader, fragment_shader);
  tangent_at = glGetAttribLocation(program, "tangent");
  glUniform1i(glGetUniformLocation(program, "normalMap"), 0);
  glUniform3f(glGetUniformLocation(program, "LightPosition"), -2.0f, 2.0f, 1.0f);
  glUniform3f(glGetUniformLocation(program, "BaseColor"), 0.8f, 0.7f, 0.5f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
