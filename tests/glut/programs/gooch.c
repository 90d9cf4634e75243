/* Gooch shading, the non-photorealistic technical-illustration model: the diffuse term blends
 * a cool colour (blue, mixed with the surface's) into a warm one (yellow) instead of dark into
 * light, with a white highlight; GLSL 1.20 with the fixed-function matrices. On the teapot, seen
 * a little from above. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "#version 120\n"
    "uniform vec3 LightPosition;\n"
    "varying float NdotL;\n"
    "varying vec3 ReflectVec;\n"
    "varying vec3 ViewVec;\n"
    "void main() {\n"
    "  vec3 ecPos = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  vec3 tnorm = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  vec3 lightVec = normalize(LightPosition - ecPos);\n"
    "  ReflectVec = normalize(reflect(-lightVec, tnorm));\n"
    "  ViewVec = normalize(-ecPos);\n"
    "  NdotL = (dot(lightVec, tnorm) + 1.0) * 0.5;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "#version 120\n"
    "uniform vec3 SurfaceColor;\n"
    "uniform vec3 WarmColor;\n"
    "uniform vec3 CoolColor;\n"
    "uniform float DiffuseWarm;\n"
    "uniform float DiffuseCool;\n"
    "varying float NdotL;\n"
    "varying vec3 ReflectVec;\n"
    "varying vec3 ViewVec;\n"
    "void main() {\n"
    "  vec3 kcool = min(CoolColor + DiffuseCool * SurfaceColor, 1.0);\n"
    "  vec3 kwarm = min(WarmColor + DiffuseWarm * SurfaceColor, 1.0);\n"
    "  vec3 kfinal = mix(kcool, kwarm, NdotL);\n"
    "  vec3 nreflect = normalize(ReflectVec);\n"
    "  vec3 nview = normalize(ViewVec);\n"
    "  float spec = max(dot(nreflect, nview), 0.0);\n"
    "  spec = pow(spec, 32.0);\n"
    "  gl_FragColor = vec4(min(kfinal + spec, 1.0), 1.0);\n"
    "}\n";

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.2f, -4.5f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(1.1);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint program;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("Gooch shading");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  glUniform3f(glGetUniformLocation(program, "LightPosition"), 0.0f, 10.0f, 4.0f);
  glUniform3f(glGetUniformLocation(program, "SurfaceColor"), 0.75f, 0.75f, 0.75f);
  glUniform3f(glGetUniformLocation(program, "WarmColor"), 0.6f, 0.6f, 0.0f);
  glUniform3f(glGetUniformLocation(program, "CoolColor"), 0.0f, 0.0f, 0.6f);
  glUniform1f(glGetUniformLocation(program, "DiffuseWarm"), 0.45f);
  glUniform1f(glGetUniformLocation(program, "DiffuseCool"), 0.45f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
