/* The lattice (the Orange Book's discard example): the brick's lighting per vertex, and a
 * fragment shader that throws away every fragment inside the holes of a lattice in texture
 * coordinates (fract of the scaled coordinates beyond a threshold in both s and t), so that
 * what is behind shows through; on GLUT's teapot, in front of a red quad. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "uniform vec3 LightPosition;\n"
    "varying float LightIntensity;\n"
    "void main() {\n"
    "  vec3 ecPosition = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  vec3 tnorm = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 lightVec = normalize(LightPosition - ecPosition);\n"
    "  LightIntensity = 0.2 + 0.8 * abs(dot(lightVec, tnorm));\n"
    "  gl_TexCoord[0] = gl_MultiTexCoord0;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "varying float LightIntensity;\n"
    "uniform vec3 Color;\n"
    "uniform vec2 Scale;\n"
    "uniform vec2 Threshold;\n"
    "void main() {\n"
    "  float ss = fract(gl_TexCoord[0].s * Scale.s);\n"
    "  float tt = fract(gl_TexCoord[0].t * Scale.t);\n"
    "  if ((ss > Threshold.s) && (tt > Threshold.t)) discard;\n"
    "  gl_FragColor = vec4(Color * LightIntensity, 1.0);\n"
    "}\n";

static GLuint program;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glUseProgram(0);
  glColor3f(0.8f, 0.1f, 0.1f);
  glBegin(GL_QUADS);
  glVertex3f(-2.0f, -2.0f, -2.0f);
  glVertex3f(2.0f, -2.0f, -2.0f);
  glVertex3f(2.0f, 2.0f, -2.0f);
  glVertex3f(-2.0f, 2.0f, -2.0f);
  glEnd();
  glUseProgram(program);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(1.2);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("lattice");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  glUniform3f(glGetUniformLocation(program, "LightPosition"), 0.0f, 2.0f, 4.0f);
  glUniform3f(glGetUniformLocation(program, "Color"), 0.9f, 0.8f, 0.3f);
  glUniform2f(glGetUniformLocation(program, "Scale"), 10.0f, 10.0f);
  glUniform2f(glGetUniformLocation(program, "Threshold"), 0.13f, 0.13f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
