/* Toon (cel) shading, the GLSL courses' first lighting shader: GLSL 1.10 reading the
 * fixed-function state — the vertex shader passes gl_NormalMatrix · gl_Normal on and
 * transforms with ftransform(); the fragment shader quantizes the diffuse intensity from
 * gl_LightSource[0] into four bands of the material's colour. The teapot, a torus and a sphere
 * from GLUT's shapes, lit from the upper left. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "varying vec3 normal;\n"
    "void main() {\n"
    "  normal = gl_NormalMatrix * gl_Normal;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "varying vec3 normal;\n"
    "uniform vec3 base;\n"
    "void main() {\n"
    "  float intensity = dot(normalize(gl_LightSource[0].position.xyz), normalize(normal));\n"
    "  float band = intensity > 0.95 ? 1.0 : intensity > 0.5 ? 0.7 : intensity > 0.25 ? 0.45 : 0.2;\n"
    "  gl_FragColor = vec4(base * band, 1.0);\n"
    "}\n";

static GLint base_at;

static void display(void) {
  const GLfloat light[4] = {-1.0f, 1.0f, 1.5f, 0.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glTranslatef(0.0f, 0.0f, -6.0f);
  glPushMatrix();
  glTranslatef(-0.9f, 0.7f, 0.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glUniform3f(base_at, 1.0f, 0.5f, 0.1f);
  glutSolidTeapot(1.0);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, -1.0f, 0.0f);
  glRotatef(60.0f, 1.0f, 0.3f, 0.0f);
  glUniform3f(base_at, 0.2f, 0.6f, 1.0f);
  glutSolidTorus(0.3, 0.8, 24, 40);
  glPopMatrix();
  glTranslatef(-1.2f, -1.3f, 0.0f);
  glUniform3f(base_at, 0.4f, 0.9f, 0.3f);
  glutSolidSphere(0.7, 32, 24);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint program;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("toon shading");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  base_at = glGetUniformLocation(program, "base");
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
