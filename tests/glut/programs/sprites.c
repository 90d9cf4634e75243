/* Point sprites from a program: a spiral of points, each sized by its vertex shader's
 * gl_PointSize (GL_VERTEX_PROGRAM_POINT_SIZE, larger nearer the eye) and drawn by its fragment
 * shader as a soft disc from gl_PointCoord (GL_POINT_SPRITE), shaded and faded towards its
 * rim, fragments outside the disc discarded, blended over what is behind. GLSL 1.20. */
#include <GL/glew.h>
#include <GL/freeglut.h>
#include <math.h>

#include "init_shader.h"

#define POINTS 120

static const char* vertex_shader =
    "#version 120\n"
    "uniform float pointScale;\n"
    "void main() {\n"
    "  vec4 ecPosition = gl_ModelViewMatrix * gl_Vertex;\n"
    "  gl_PointSize = pointScale / -ecPosition.z;\n"
    "  gl_FrontColor = gl_Color;\n"
    "  gl_Position = gl_ProjectionMatrix * ecPosition;\n"
    "}\n";
static const char* fragment_shader =
    "#version 120\n"
    "void main() {\n"
    "  vec2 p = gl_PointCoord * 2.0 - 1.0;\n"
    "  float r2 = dot(p, p);\n"
    "  if (r2 > 1.0) discard;\n"
    "  float shade = 1.0 - r2;\n"
    "  gl_FragColor = vec4(gl_Color.rgb * (0.3 + 0.7 * shade), 1.0 - r2 * r2);\n"
    "}\n";

static void display(void) {
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glBegin(GL_POINTS);
  for (i = POINTS - 1; i >= 0; --i) { /* back to front, as the blending needs */
    const double a = 0.35 * i, r = 0.3 + 0.02 * i;
    glColor3f((GLfloat)(0.5 + 0.5 * sin(a)), (GLfloat)(0.5 + 0.5 * cos(0.7 * a)), 0.8f);
    glVertex3f((GLfloat)(r * cos(a)), (GLfloat)(r * sin(a)), (GLfloat)(0.01 * i));
  }
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint program;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("point sprites");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  glUniform1f(glGetUniformLocation(program, "pointScale"), 150.0f);
  glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
  glEnable(GL_POINT_SPRITE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
