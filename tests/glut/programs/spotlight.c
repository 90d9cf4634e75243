/* A spotlight per fragment from the fixed-function light's state: gl_LightSource[0]'s position,
 * spotDirection, spotCosCutoff, spotExponent and attenuation (set by glLight) read in the
 * fragment shader, which lights a finely divided floor and a teapot with the spot's cone,
 * smoothed at its edge, diffuse and Blinn–Phong specular with gl_FrontMaterial's colours. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "varying vec3 ecPosition;\n"
    "varying vec3 normal;\n"
    "void main() {\n"
    "  ecPosition = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  normal = gl_NormalMatrix * gl_Normal;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* fragment_shader =
    "varying vec3 ecPosition;\n"
    "varying vec3 normal;\n"
    "void main() {\n"
    "  vec3 n = normalize(normal);\n"
    "  vec3 toLight = gl_LightSource[0].position.xyz - ecPosition;\n"
    "  float d = length(toLight);\n"
    "  vec3 l = toLight / d;\n"
    "  float spot = dot(-l, normalize(gl_LightSource[0].spotDirection));\n"
    "  float inside = smoothstep(gl_LightSource[0].spotCosCutoff,\n"
    "                            gl_LightSource[0].spotCosCutoff + 0.02, spot);\n"
    "  float attenuation = inside * pow(max(spot, 0.0), gl_LightSource[0].spotExponent) /\n"
    "      (gl_LightSource[0].constantAttenuation + gl_LightSource[0].linearAttenuation * d);\n"
    "  float diffuse = max(dot(n, l), 0.0);\n"
    "  vec3 h = normalize(l + normalize(-ecPosition));\n"
    "  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) : 0.0;\n"
    "  vec3 color = gl_FrontMaterial.ambient.rgb * 0.3 +\n"
    "      attenuation * (gl_FrontMaterial.diffuse.rgb * diffuse +\n"
    "                     gl_FrontMaterial.specular.rgb * specular);\n"
    "  gl_FragColor = vec4(color, 1.0);\n"
    "}\n";

static void material(GLfloat r, GLfloat g, GLfloat b) {
  const GLfloat diffuse[4] = {r, g, b, 1.0f};
  const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT, diffuse);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

static void display(void) {
  const GLfloat position[4] = {1.0f, 3.0f, 1.0f, 1.0f};
  const GLfloat direction[3] = {-0.3f, -1.0f, -0.4f};
  int i, j;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 3.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 6.0f);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
  material(0.7f, 0.7f, 0.75f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (i = -10; i < 10; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (j = -10; j <= 10; ++j) {
      glVertex3f(0.3f * (GLfloat)j, 0.0f, 0.3f * (GLfloat)i);
      glVertex3f(0.3f * (GLfloat)j, 0.0f, 0.3f * (GLfloat)(i + 1));
    }
    glEnd();
  }
  material(0.9f, 0.4f, 0.2f);
  glTranslatef(0.0f, 0.6f, 0.0f);
  glutSolidTeapot(0.8);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("spotlight");
  init_glew();
  InitShader(vertex_shader, fragment_shader);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
