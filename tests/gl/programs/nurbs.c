/* GLU's NURBS (GLU 1.3 §7), as the red book's surface.c, trim.c and curve programs use them: a
 * lit bicubic hill with automatic normals, the same surface trimmed by a piecewise linear loop
 * and a NURBS curve loop, outlined as polygons and as patches, a rational circle, a surface with
 * a colour map, the tessellator mode's callbacks, the properties, and the errors. */
#include <math.h>

#include "window.h"

#define CELL 96

static GLUnurbs* nurb;
static GLfloat hill[4][4][3];
static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static int vertices, normals, begins;

static void GLAPIENTRY on_error(GLenum e) {
  printf("  error: %s\n", (const char*)gluErrorString(e));
}
static void GLAPIENTRY on_begin(GLenum mode) {
  (void)mode;
  ++begins;
}
static void GLAPIENTRY on_vertex(GLfloat* v) {
  (void)v;
  ++vertices;
}
static void GLAPIENTRY on_normal(GLfloat* n) {
  if (fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1) < 1e-3) ++normals;
}
static void GLAPIENTRY on_end(void) {}

static void cell(int i, int j) {
  glViewport(i * CELL, j * CELL, CELL, CELL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45, 1, 3, 8);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -5);
  glRotatef(330, 1, 0, 0);
}

static void surface(void) {
  gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &hill[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
}

void init(void) {
  static const GLfloat diffuse[4] = {0.7f, 0.7f, 0.7f, 1}, specular[4] = {1, 1, 1, 1};
  int u, v;
  /* surface.c's control points: a hill in the middle, −3 to 3 in x and y. */
  for (u = 0; u < 4; ++u)
    for (v = 0; v < 4; ++v) {
      hill[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
      hill[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
      hill[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
    }
  glClearColor(0, 0, 0, 1);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 100);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  nurb = gluNewNurbsRenderer();
  gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25);
  gluNurbsCallback(nurb, GLU_ERROR, (_GLUfuncptr)on_error);
}

void display(void) {
  /* trim.c's loops: the domain's edge counter-clockwise, and inside it a hole made of a
   * piecewise linear curve and a cubic. */
  static GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  static GLfloat pwl[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};
  static GLfloat curve[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
  static GLfloat curve_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  /* A unit circle as a rational quadratic: four quarter arcs. */
  static GLfloat circle[9][4];
  static GLfloat circle_knots[12] = {0, 0, 0, 0.25f, 0.25f, 0.5f, 0.5f, 0.75f, 0.75f, 1, 1, 1};
  static GLfloat colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
  static GLfloat linear[4] = {0, 0, 1, 1};
  GLfloat value;
  int k;
  for (k = 0; k < 9; ++k) {
    static const float x[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, y[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    const float w = (k % 2 == 1) ? 0.70710678f : 1.0f;
    circle[k][0] = 2 * x[k] * w;
    circle[k][1] = 2 * y[k] * w;
    circle[k][2] = 0;
    circle[k][3] = w;
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* Row 0: the lit hill, filled; trimmed. */
  glEnable(GL_LIGHTING);
  cell(0, 0);
  gluBeginSurface(nurb);
  surface();
  gluEndSurface(nurb);
  cell(1, 0);
  gluBeginSurface(nurb);
  surface();
  gluBeginTrim(nurb);
  gluPwlCurve(nurb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
  gluBeginTrim(nurb);
  gluPwlCurve(nurb, 3, &pwl[0][0], 2, GLU_MAP1_TRIM_2);
  gluNurbsCurve(nurb, 8, curve_knots, 2, &curve[0][0], 4, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
  gluEndSurface(nurb);
  glDisable(GL_LIGHTING);

  /* Row 1: outlines of the polygons and of the patch, unlit; a colour map. */
  glColor3f(1, 1, 1);
  cell(0, 1);
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
  gluBeginSurface(nurb);
  surface();
  gluBeginTrim(nurb);
  gluPwlCurve(nurb, 3, &pwl[0][0], 2, GLU_MAP1_TRIM_2);
  gluNurbsCurve(nurb, 8, curve_knots, 2, &curve[0][0], 4, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
  gluEndSurface(nurb);
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL);
  cell(1, 1);
  gluBeginSurface(nurb);
  surface();
  gluNurbsSurface(nurb, 4, linear, 4, linear, 2 * 4, 4, &colors[0][0][0], 2, 2, GL_MAP2_COLOR_4);
  gluEndSurface(nurb);

  /* The circle, as a curve. */
  glViewport(0, 0, 2 * CELL, 2 * CELL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4, 4, -4, 4, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 0.5f, 0);
  gluBeginCurve(nurb);
  gluNurbsCurve(nurb, 12, circle_knots, 4, &circle[0][0], 3, GL_MAP1_VERTEX_4);
  gluEndCurve(nurb);

  /* The tessellator mode: the callbacks get the vertices and unit normals, and GL nothing. */
  cell(0, 0);
  gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
  gluNurbsCallback(nurb, GLU_NURBS_BEGIN, (_GLUfuncptr)on_begin);
  gluNurbsCallback(nurb, GLU_NURBS_VERTEX, (_GLUfuncptr)on_vertex);
  gluNurbsCallback(nurb, GLU_NURBS_NORMAL, (_GLUfuncptr)on_normal);
  gluNurbsCallback(nurb, GLU_NURBS_END, (_GLUfuncptr)on_end);
  gluBeginSurface(nurb);
  surface();
  gluEndSurface(nurb);
  printf("tessellator: primitives %s, vertices %s, a unit normal for each: %s\n",
         begins > 0 ? "yes" : "no", vertices > 16 ? "many" : "few",
         normals == vertices ? "yes" : "no");
  gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_RENDERER);

  /* Properties. */
  gluGetNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, &value);
  printf("sampling tolerance %g\n", value);
  gluGetNurbsProperty(nurb, GLU_PARAMETRIC_TOLERANCE, &value);
  printf("parametric tolerance %g\n", value);
  gluGetNurbsProperty(nurb, GLU_U_STEP, &value);
  printf("u step %g\n", value);
  gluGetNurbsProperty(nurb, GLU_SAMPLING_METHOD, &value);
  printf("sampling method is path length: %d\n", value == GLU_PATH_LENGTH);
  gluGetNurbsProperty(nurb, GLU_DISPLAY_MODE, &value);
  printf("display mode is fill: %d\n", value == GLU_FILL);
  gluGetNurbsProperty(nurb, GLU_CULLING, &value);
  printf("culling %g\n", value);
  gluGetNurbsProperty(nurb, GLU_AUTO_LOAD_MATRIX, &value);
  printf("auto load matrix %g\n", value);

  /* Errors. */
  printf("end surface without begin:\n");
  gluEndSurface(nurb);
  printf("end curve without begin:\n");
  gluEndCurve(nurb);
  printf("a polyline outside a trim:\n");
  gluBeginSurface(nurb);
  gluPwlCurve(nurb, 3, &pwl[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndSurface(nurb);
  printf("a trim outside a surface:\n");
  gluBeginTrim(nurb);
  gluEndTrim(nurb);
  printf("order 30:\n");
  gluBeginCurve(nurb);
  gluNurbsCurve(nurb, 8, knots, 3, &hill[0][0][0], 30, GL_MAP1_VERTEX_3);
  gluEndCurve(nurb);
  printf("too few knots:\n");
  gluBeginCurve(nurb);
  gluNurbsCurve(nurb, 6, knots, 3, &hill[0][0][0], 4, GL_MAP1_VERTEX_3);
  gluEndCurve(nurb);
  printf("bad properties:\n");
  gluNurbsProperty(nurb, 12345, 1);
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, 7);
  gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, 7);
  print_errors("GL");
  gluDeleteNurbsRenderer(nurb);
}

int main(int argc, char** argv) {
  struct window w = {2 * CELL, 2 * CELL, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
