/* The procedural brick (the Orange Book's first example): the vertex shader lights each vertex
 * from a uniform light position (diffuse and specular, one intensity) and passes the model's
 * x and y on; the fragment shader finds the brick and mortar from fract() and step() of the
 * position in brick units, every other row offset by half a brick, and mixes their colours by
 * the light. On a square facing the eye and on a sphere. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "uniform vec3 LightPosition;\n"
    "const float SpecularContribution = 0.3;\n"
    "const float DiffuseContribution = 1.0 - SpecularContribution;\n"
    "varying float LightIntensity;\n"
    "varying vec2 MCposition;\n"
    "void main() {\n"
    "  vec3 ecPosition = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  vec3 tnorm = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 lightVec = normalize(LightPosition - ecPosition);\n"
    "  vec3 reflectVec = reflect(-lightVec, tnorm);\n"
    "  vec3 viewVec = normalize(-ecPosition);\n"
    "  float diffuse = max(dot(lightVec, tnorm), 0.0);\n"
    "  float spec = 0.0;\n"
    "  if (diffuse > 0.0) {\n"
    "    spec = max(dot(reflectVec, viewVec), 0.0);\n"
    "    spec = pow(spec, 16.0);\n"
    "  }\n"
    "  LightIntensity = DiffuseContribution * diffuse + SpecularContribution * spec;\n"
    "  MCposition = gl_Vertex.xy;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "uniform vec3 BrickColor, MortarColor;\n"
    "uniform vec2 BrickSize;\n"
    "uniform vec2 BrickPct;\n"
    "varying vec2 MCposition;\n"
    "varying float LightIntensity;\n"
    "void main() {\n"
    "  vec3 color;\n"
    "  vec2 position, useBrick;\n"
    "  position = MCposition / BrickSize;\n"
    "  if (fract(position.y * 0.5) > 0.5)\n"
    "    position.x += 0.5;\n"
    "  position = fract(position);\n"
    "  useBrick = step(position, BrickPct);\n"
    "  color = mix(MortarColor, BrickColor, useBrick.x * useBrick.y);\n"
    "  color *= LightIntensity;\n"
    "  gl_FragColor = vec4(color, 1.0);\n"
    "}\n";

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glPushMatrix();
  glTranslatef(-0.9f, 0.0f, 0.0f);
  glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(-0.9f, -1.2f);
  glVertex2f(0.9f, -1.2f);
  glVertex2f(0.9f, 1.2f);
  glVertex2f(-0.9f, 1.2f);
  glEnd();
  glPopMatrix();
  glTranslatef(1.1f, 0.0f, 0.0f);
  glutSolidSphere(0.8, 40, 30);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint program;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("brick");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  glUniform3f(glGetUniformLocation(program, "LightPosition"), 0.0f, 0.0f, 4.0f);
  glUniform3f(glGetUniformLocation(program, "BrickColor"), 1.0f, 0.3f, 0.2f);
  glUniform3f(glGetUniformLocation(program, "MortarColor"), 0.85f, 0.86f, 0.84f);
  glUniform2f(glGetUniformLocation(program, "BrickSize"), 0.3f, 0.15f);
  glUniform2f(glGetUniformLocation(program, "BrickPct"), 0.9f, 0.85f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
