/* Vertex displacement: the vertex shader twists a shape about the y axis by an angle that grows
 * with the height (a uniform `twist`, radians per unit), turning each vertex and its normal
 * alike, then lights it per vertex; a tall box made of many thin slices and GLUT's teapot. The
 * idle callback turns the twist a step a frame. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "#version 120\n"
    "uniform float twist;\n"
    "void main() {\n"
    "  float angle = twist * gl_Vertex.y;\n"
    "  float c = cos(angle), s = sin(angle);\n"
    "  mat2 r = mat2(c, s, -s, c);\n"
    "  vec4 v = vec4(gl_Vertex.x, gl_Vertex.y, gl_Vertex.z, 1.0);\n"
    "  v.xz = r * gl_Vertex.xz;\n"
    "  vec3 n = gl_Normal;\n"
    "  n.xz = r * gl_Normal.xz;\n"
    "  vec3 en = normalize(gl_NormalMatrix * n);\n"
    "  float d = max(dot(en, normalize(vec3(0.4, 0.5, 1.0))), 0.0);\n"
    "  gl_FrontColor = vec4(gl_Color.rgb * (0.25 + 0.75 * d), 1.0);\n"
    "  gl_Position = gl_ModelViewProjectionMatrix * v;\n"
    "}\n";
static const char* fragment_shader = "void main() { gl_FragColor = gl_Color; }\n";

static GLint twist_at;
static GLfloat twist = 0.4f;

/* A box of 24 slices from y = −1.5 to 1.5, each face a quad strip. */
static void column(void) {
  int face, i;
  static const GLfloat x[5] = {-0.4f, 0.4f, 0.4f, -0.4f, -0.4f};
  static const GLfloat z[5] = {0.4f, 0.4f, -0.4f, -0.4f, 0.4f};
  for (face = 0; face < 4; ++face) {
    const GLfloat nx = -(z[face + 1] - z[face]) / 0.8f, nz = (x[face + 1] - x[face]) / 0.8f;
    glBegin(GL_QUAD_STRIP);
    glNormal3f(nx, 0.0f, nz);
    for (i = 0; i <= 24; ++i) {
      const GLfloat y = -1.5f + 3.0f * (GLfloat)i / 24.0f;
      glVertex3f(x[face], y, z[face]);
      glVertex3f(x[face + 1], y, z[face + 1]);
    }
    glEnd();
  }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUniform1f(twist_at, twist);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glTranslatef(-1.0f, 0.0f, 0.0f);
  glColor3f(0.3f, 0.7f, 0.9f);
  column();
  glPopMatrix();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glColor3f(0.9f, 0.6f, 0.2f);
  glutSolidTeapot(0.7);
  glutSwapBuffers();
}

static void idle(void) {
  twist += 0.3f;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  GLuint program;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("twist");
  init_glew();
  program = InitShader(vertex_shader, fragment_shader);
  twist_at = glGetUniformLocation(program, "twist");
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.95f, 0.95f, 0.95f, 1.0f);
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
