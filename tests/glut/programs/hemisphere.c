/* Hemisphere lighting (the Orange Book's): the light of a sky above and a ground below, mixed
 * per vertex by how far the normal turns towards the sky, a = ½ + ½ cos θ; on GLUT's teapot and
 * torus, as GLSL 1.10 with the fixed-function matrices. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "uniform vec3 LightPosition;\n"
    "uniform vec3 SkyColor;\n"
    "uniform vec3 GroundColor;\n"
    "varying vec3 DiffuseColor;\n"
    "void main() {\n"
    "  vec3 ecPosition = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  vec3 tnorm = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 lightVec = normalize(LightPosition - ecPosition);\n"
    "  float costheta = dot(tnorm, lightVec);\n"
    "  float a = 0.5 + 0.5 * costheta;\n"
    "  DiffuseColor = mix(GroundColor, SkyColor, a);\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "varying vec3 DiffuseColor;\n"
    "void main() { gl_FragColor = vec4(DiffuseColor, 1.0); }\n";

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.5f);
  glPushMatrix();
  glTranslatef(-0.6f, 0.6f, 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTeapot(1.0);
  glPopMatrix();
  glTranslatef(0.9f, -1.1f, 0.0f);
  glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTorus(0.3, 0.8, 20, 36);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint program;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("hemisphere lighting");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  glUniform3f(glGetUniformLocation(program, "LightPosition"), 0.0f, 10.0f, 0.0f);
  glUniform3f(glGetUniformLocation(program, "SkyColor"), 0.6f, 0.8f, 1.0f);
  glUniform3f(glGetUniformLocation(program, "GroundColor"), 0.25f, 0.2f, 0.1f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
