/* GLU's polygon tessellator (GLU 1.3 §5), as the red book's tess.c and tesswind.c use it: a
 * rectangle with a triangular hole, a self-crossing star whose crossings the combine callback
 * makes, nested contours under each winding rule, boundary-only output, edge flags drawing only
 * the boundary in line mode, a polygon in a tilted plane with the normal left to GLU, a given
 * normal, the GLU 1.1 interface; and the error callback for calls out of order, bad properties,
 * a crossing without a combine callback. What the callbacks receive is printed as the area of
 * the triangles and the loops' count and length, which do not depend on how a region is cut. */
#include <math.h>
#include <string.h>

#include "window.h"

#define CELL 64

static GLUtesselator* tess;
static GLenum mode;
static int count;
static GLdouble first[3], previous[3];
static double area, perimeter;
static int loops;

static GLdouble pool[256][3];
static int pooled;

static void GLAPIENTRY on_begin(GLenum m) {
  mode = m;
  count = 0;
  if (m == GL_LINE_LOOP) ++loops;
  glBegin(m);
}

static double twice_area(const GLdouble* a, const GLdouble* b, const GLdouble* c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/* Decodes what GLU draws into triangles (or loop edges) to measure it. */
static void GLAPIENTRY on_vertex(void* data) {
  const GLdouble* v = (const GLdouble*)data;
  static GLdouble strip[2][3];
  glVertex3dv(v);
  if (mode == GL_LINE_LOOP) {
    if (count == 0) memcpy(first, v, sizeof first);
    else perimeter += hypot(v[0] - previous[0], v[1] - previous[1]);
    memcpy(previous, v, sizeof previous);
  } else if (mode == GL_TRIANGLES) {
    if (count % 3 == 0) memcpy(first, v, sizeof first);
    if (count % 3 == 2) area += twice_area(first, previous, v) / 2;
    memcpy(previous, v, sizeof previous);
  } else if (mode == GL_TRIANGLE_FAN) {
    if (count == 0) memcpy(first, v, sizeof first);
    if (count >= 2) area += twice_area(first, previous, v) / 2;
    memcpy(previous, v, sizeof previous);
  } else if (mode == GL_TRIANGLE_STRIP) {
    if (count >= 2)
      area += (count % 2 == 0 ? twice_area(strip[0], strip[1], v) : twice_area(strip[1], strip[0], v)) / 2;
    memcpy(strip[0], strip[1], sizeof strip[0]);
    memcpy(strip[1], v, sizeof strip[1]);
  }
  ++count;
}

static void GLAPIENTRY on_end(void) {
  if (mode == GL_LINE_LOOP && count > 1) perimeter += hypot(first[0] - previous[0], first[1] - previous[1]);
  glEnd();
}

static void GLAPIENTRY on_combine(GLdouble coords[3], void* data[4], GLfloat weights[4], void** out) {
  (void)data;
  (void)weights;
  if (pooled == 256) return;
  memcpy(pool[pooled], coords, sizeof pool[pooled]);
  *out = pool[pooled++];
}

static void GLAPIENTRY on_error(GLenum e) {
  printf("  error: %s\n", (const char*)gluErrorString(e));
}

static void GLAPIENTRY on_edge_flag(GLboolean flag) {
  glEdgeFlag(flag);
}

static void cell(int i, int j) {
  glViewport(i * CELL, j * CELL, CELL, CELL);
}

/* One polygon of the given contours (each `sizes[k]` vertices of `points`). */
static void polygon(GLdouble (*points)[3], const int* sizes, int contours) {
  int k, v = 0;
  gluTessBeginPolygon(tess, NULL);
  for (k = 0; k < contours; ++k) {
    int i;
    gluTessBeginContour(tess);
    for (i = 0; i < sizes[k]; ++i, ++v) gluTessVertex(tess, points[v], points[v]);
    gluTessEndContour(tess);
  }
  gluTessEndPolygon(tess);
}

static void report(const char* what) {
  printf("%s: area %.4f", what, area);
  if (loops > 0) printf(", %d loops of length %.4f", loops, perimeter);
  printf("\n");
  area = perimeter = 0;
  loops = 0;
}

static GLdouble frame[7][3] = {{-0.8, -0.8, 0}, {0.8, -0.8, 0}, {0.8, 0.8, 0}, {-0.8, 0.8, 0},
                               {-0.4, -0.4, 0}, {0.0, 0.5, 0},  {0.4, -0.4, 0}};
static const int frame_sizes[2] = {4, 3};
static GLdouble star[5][3] = {{0.0, 0.9, 0},   {0.53, -0.73, 0}, {-0.86, 0.28, 0},
                              {0.86, 0.28, 0}, {-0.53, -0.73, 0}};
static const int star_size[1] = {5};
/* tesswind.c's kind of contours: two squares one way, one the other, overlapping a fourth. */
static GLdouble nested[16][3] = {
    {-0.9, -0.9, 0}, {0.5, -0.9, 0}, {0.5, 0.5, 0},   {-0.9, 0.5, 0},  {-0.6, -0.6, 0}, {0.2, -0.6, 0},
    {0.2, 0.2, 0},   {-0.6, 0.2, 0}, {-0.35, -0.35, 0}, {-0.35, 0.05, 0}, {0.05, 0.05, 0}, {0.05, -0.35, 0},
    {-0.1, -0.1, 0}, {0.85, -0.1, 0}, {0.85, 0.85, 0}, {-0.1, 0.85, 0}};
static const int nested_sizes[4] = {4, 4, 4, 4};
/* A pentagon in the plane x + y + z = 0, seen from (1, 1, 1): GLU finds the plane. */
static GLdouble tilted[5][3];

void init(void) {
  int k;
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  tess = gluNewTess();
  gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr)on_begin);
  gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)on_vertex);
  gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr)on_end);
  gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr)on_combine);
  gluTessCallback(tess, GLU_TESS_ERROR, (_GLUfuncptr)on_error);
  for (k = 0; k < 5; ++k) {
    const double a = 2 * 3.14159265358979 * k / 5, u = 0.8 * cos(a), v = 0.8 * sin(a);
    /* u along (1, −1, 0)/√2, v along (1, 1, −2)/√6 */
    tilted[k][0] = u / sqrt(2) + v / sqrt(6);
    tilted[k][1] = -u / sqrt(2) + v / sqrt(6);
    tilted[k][2] = -2 * v / sqrt(6);
  }
}

void display(void) {
  static const GLenum rules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO,
                                  GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_NEGATIVE,
                                  GLU_TESS_WINDING_ABS_GEQ_TWO};
  static const char* names[5] = {"odd", "nonzero", "positive", "negative", "abs_geq_two"};
  GLdouble value;
  int k;
  glClear(GL_COLOR_BUFFER_BIT);

  /* Row 0: the red book's tess.c — the rectangle with a hole, the star under two rules. */
  cell(0, 0);
  glColor3f(0.9f, 0.3f, 0.2f);
  polygon(frame, frame_sizes, 2);
  report("frame");
  cell(1, 0);
  glColor3f(0.3f, 0.8f, 0.3f);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
  polygon(star, star_size, 1);
  report("star, positive");
  cell(2, 0);
  glColor3f(0.9f, 0.8f, 0.2f);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  polygon(star, star_size, 1);
  report("star, odd");
  printf("combined %s\n", pooled > 0 ? "crossings" : "nothing");

  /* Rows 1 and 2: the nested contours under each rule. */
  for (k = 0; k < 5; ++k) {
    char what[64];
    cell(k % 4, 1 + k / 4);
    glColor3f(0.3f + 0.15f * k, 0.5f, 0.9f - 0.15f * k);
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, rules[k]);
    polygon(nested, nested_sizes, 4);
    snprintf(what, sizeof what, "nested, %s", names[k]);
    report(what);
  }

  /* Boundary only: the nested contours' non-zero outline, and the star's odd one. */
  glColor3f(1, 1, 1);
  gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
  cell(1, 2);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
  polygon(nested, nested_sizes, 4);
  report("nested outline, nonzero");
  cell(2, 2);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  polygon(star, star_size, 1);
  report("star outline, odd");
  gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);

  /* Edge flags: in line mode only the region's boundary is drawn. */
  cell(3, 2);
  glColor3f(1, 0.6f, 0.2f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)on_edge_flag);
  polygon(frame, frame_sizes, 2);
  report("frame, edge flags");
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
  polygon(star, star_size, 1);
  report("star, nonzero, edge flags");
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG, NULL);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  /* Row 3: a tilted pentagon with the normal GLU finds; a given normal facing away, which the
   * positive rule leaves out; the old interface. */
  cell(0, 3);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -4, 4);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(1, 1, 1, 0, 0, 0, 0, 0, 1);
  glColor3f(0.8f, 0.4f, 0.9f);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
  {
    static const int size[1] = {5};
    polygon(tilted, size, 1);
    report("tilted pentagon");
    gluTessNormal(tess, -1, -1, -1);
    polygon(tilted, size, 1);
    report("tilted pentagon, normal away");
    gluTessNormal(tess, 0, 0, 0);
  }
  glLoadIdentity();
  cell(1, 3);
  glColor3f(0.2f, 0.9f, 0.9f);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  gluBeginPolygon(tess);
  for (k = 0; k < 4; ++k) gluTessVertex(tess, frame[k], frame[k]);
  gluNextContour(tess, GLU_INTERIOR);
  for (k = 4; k < 7; ++k) gluTessVertex(tess, frame[k], frame[k]);
  gluEndPolygon(tess);
  report("gluBeginPolygon frame");

  /* The properties, and the errors. */
  gluGetTessProperty(tess, GLU_TESS_WINDING_RULE, &value);
  printf("winding rule %.0f\n", value);
  gluGetTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, &value);
  printf("boundary only %.0f\n", value);
  gluGetTessProperty(tess, GLU_TESS_TOLERANCE, &value);
  printf("tolerance %g\n", value);
  printf("out of order:\n");
  gluTessVertex(tess, frame[0], frame[0]);
  gluTessEndPolygon(tess);
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginPolygon(tess, NULL);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  printf("bad properties:\n");
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, 7);
  gluTessProperty(tess, GLU_TESS_TOLERANCE, 2);
  gluTessProperty(tess, 12345, 0);
  gluGetTessProperty(tess, 12345, &value);
  printf("  unknown property reads %g\n", value);
  gluTessCallback(tess, 12345, NULL);
  gluGetTessProperty(tess, GLU_TESS_WINDING_RULE, &value);
  printf("  winding rule still %.0f\n", value);
  printf("a crossing without combine:\n");
  gluTessCallback(tess, GLU_TESS_COMBINE, NULL);
  cell(2, 3);
  polygon(star, star_size, 1);
  report("  star without combine");
  gluDeleteTess(tess);
}

int main(int argc, char** argv) {
  struct window w = {4 * CELL, 4 * CELL, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
