/* Fog in a fragment shader: a row of spheres going away from the eye, each lit per vertex, and
 * the fragment shader blending to the fog colour by the eye distance it interpolates — linear
 * fog from gl_Fog.start to gl_Fog.end (glFog's state as GLSL 1.10's built-in uniform) on the
 * left of the window, GL's exp2 fog by gl_Fog.density on the right. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "varying float distance;\n"
    "void main() {\n"
    "  vec4 ecPosition = gl_ModelViewMatrix * gl_Vertex;\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  float d = max(dot(n, normalize(vec3(0.3, 0.8, 0.6))), 0.0);\n"
    "  gl_FrontColor = vec4(gl_Color.rgb * (0.3 + 0.7 * d), 1.0);\n"
    "  distance = length(ecPosition.xyz);\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "uniform bool exponential;\n"
    "varying float distance;\n"
    "void main() {\n"
    "  float f;\n"
    "  if (exponential) {\n"
    "    float k = gl_Fog.density * distance;\n"
    "    f = exp(-k * k);\n"
    "  } else {\n"
    "    f = (gl_Fog.end - distance) * gl_Fog.scale;\n"
    "  }\n"
    "  f = clamp(f, 0.0, 1.0);\n"
    "  gl_FragColor = vec4(mix(gl_Fog.color.rgb, gl_Color.rgb, f), 1.0);\n"
    "}\n";

static GLint exponential_at;

static void display(void) {
  int side, i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (side = 0; side < 2; ++side) {
    glViewport(side * 200, 0, 200, 400);
    glUniform1i(exponential_at, side);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.5f, -3.0f);
    for (i = 0; i < 6; ++i) {
      glColor3f(0.9f - 0.1f * (GLfloat)i, 0.3f + 0.1f * (GLfloat)i, 0.4f);
      glutSolidSphere(0.45, 24, 16);
      glTranslatef(i % 2 ? 0.6f : -0.6f, 0.25f, -1.6f);
    }
  }
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint program;
  const GLfloat fog_color[4] = {0.7f, 0.75f, 0.8f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("fog");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  exponential_at = glGetUniformLocation(program, "exponential");
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 11.0f);
  glFogf(GL_FOG_DENSITY, 0.16f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 0.5, 1.0, 30.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(fog_color[0], fog_color[1], fog_color[2], 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
