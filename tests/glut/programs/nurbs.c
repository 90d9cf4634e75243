/* GLU's NURBS: a cubic NURBS curve through eight control points (their polygon drawn in grey)
 * and, beside it, a bicubic surface on a 4 x 4 grid of control points with a hill in the
 * middle, shown as its outline polygons; both sampled at fixed steps of the parameter
 * (GLU_DOMAIN_DISTANCE), as GLU's sample implementation and Facet's GLU both can. The
 * argument "rational" gives two of the curve's points weight 3 (a rational curve). */
#include <GL/freeglut.h>
#include <string.h>

static GLUnurbs* nurb;
static GLfloat curve[8][4];
static GLfloat surface[4][4][3];
static int rational = 0;

static void make_data(void) {
  static const GLfloat xy[8][2] = {{-4.0f, -1.5f}, {-3.0f, 1.5f}, {-2.0f, -1.0f}, {-1.0f, 1.8f},
                                   {0.0f, -1.8f},  {1.0f, 1.0f},  {2.0f, -1.5f},  {3.0f, 1.2f}};
  for (int i = 0; i < 8; ++i) {
    const GLfloat w = (rational && (i == 2 || i == 5)) ? 3.0f : 1.0f;
    curve[i][0] = xy[i][0] * w;
    curve[i][1] = xy[i][1] * w;
    curve[i][2] = 0.0f;
    curve[i][3] = w;
  }
  for (int u = 0; u < 4; ++u)
    for (int v = 0; v < 4; ++v) {
      surface[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
      surface[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
      surface[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -1.0f;
    }
}

static void display(void) {
  static GLfloat curve_knots[12] = {0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5};
  static GLfloat surface_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glPushMatrix();
  glTranslatef(-4.5f, 2.5f, 0.0f);
  glColor3f(0.5f, 0.5f, 0.5f);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 8; ++i) glVertex2f(curve[i][0] / curve[i][3], curve[i][1] / curve[i][3]);
  glEnd();
  glColor3f(1.0f, 1.0f, 0.0f);
  gluBeginCurve(nurb);
  gluNurbsCurve(nurb, 12, curve_knots, 4, &curve[0][0], 4, GL_MAP1_VERTEX_4);
  gluEndCurve(nurb);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(2.0f, -2.5f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
  glColor3f(0.3f, 0.8f, 1.0f);
  gluBeginSurface(nurb);
  gluNurbsSurface(nurb, 8, surface_knots, 8, surface_knots, 4 * 3, 3, &surface[0][0][0], 4, 4,
                  GL_MAP2_VERTEX_3);
  gluEndSurface(nurb);
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-10.0, 10.0, -7.5, 7.5, -20.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  rational = argc > 1 && strcmp(argv[1], "rational") == 0;
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 300);
  glutCreateWindow("nurbs");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  make_data();
  nurb = gluNewNurbsRenderer();
  gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
  gluNurbsProperty(nurb, GLU_U_STEP, 8.0f);
  gluNurbsProperty(nurb, GLU_V_STEP, 10.0f);
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
