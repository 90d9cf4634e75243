/* A planar shadow with the stencil buffer: a lit torus over a checkered floor; the floor
 * marks the stencil buffer where it is drawn, then the torus is flattened onto the floor's
 * plane by the shadow projection matrix (from the light's position and the plane's equation)
 * and drawn dark and blended once per pixel — GL_EQUAL then GL_INCR in the stencil test, so
 * that overlapping triangles darken no pixel twice — with polygon offset against the floor.
 * The arrow keys move the light. */
#include <GL/freeglut.h>

static GLfloat light[4] = {1.5f, 4.0f, 1.0f, 1.0f};

/* The matrix that projects onto the plane p·x = 0 from the point light l. */
static void shadow_matrix(GLfloat m[16], const GLfloat p[4], const GLfloat l[4]) {
  const GLfloat dot = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m[col * 4 + row] = (row == col ? dot : 0.0f) - l[row] * p[col];
}

static void floor_quads(void) {
  glNormal3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  for (int i = -4; i < 4; ++i)
    for (int j = -4; j < 4; ++j) {
      const GLfloat c = ((i + j) & 1) ? 0.8f : 0.5f;
      glColor3f(c, c, c * 0.9f);
      glVertex3f((GLfloat)i, 0.0f, (GLfloat)j);
      glVertex3f((GLfloat)i, 0.0f, (GLfloat)(j + 1));
      glVertex3f((GLfloat)(i + 1), 0.0f, (GLfloat)(j + 1));
      glVertex3f((GLfloat)(i + 1), 0.0f, (GLfloat)j);
    }
  glEnd();
}

static void torus(void) {
  glPushMatrix();
  glTranslatef(0.0f, 1.2f, 0.0f);
  glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTorus(0.25, 0.7, 16, 32);
  glPopMatrix();
}

static void display(void) {
  static const GLfloat plane[4] = {0.0f, 1.0f, 0.0f, 0.0f};
  GLfloat shadow[16];
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  /* The floor, marking the stencil buffer with 1. */
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glEnable(GL_COLOR_MATERIAL);
  floor_quads();
  glDisable(GL_COLOR_MATERIAL);
  /* The shadow: on the floor only, each pixel once. */
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -1.0f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_LIGHTING);
  glColor4f(0.0f, 0.0f, 0.0f, 0.5f);
  shadow_matrix(shadow, plane, light);
  glPushMatrix();
  glMultMatrixf(shadow);
  torus();
  glPopMatrix();
  glEnable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_STENCIL_TEST);
  /* The torus itself. */
  torus();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 4.0, 7.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
}

static void special(int key, int x, int y) {
  (void)x;
  (void)y;
  if (key == GLUT_KEY_LEFT) light[0] -= 0.5f;
  if (key == GLUT_KEY_RIGHT) light[0] += 0.5f;
  if (key == GLUT_KEY_UP) light[2] -= 0.5f;
  if (key == GLUT_KEY_DOWN) light[2] += 0.5f;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  static const GLfloat torus_diffuse[] = {0.9f, 0.4f, 0.2f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(320, 240);
  glutCreateWindow("planar shadow");
  glMaterialfv(GL_FRONT, GL_DIFFUSE, torus_diffuse);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glClearColor(0.1f, 0.1f, 0.2f, 0.0f);
  glClearStencil(0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutSpecialFunc(special);
  glutMainLoop();
  return 0;
}
