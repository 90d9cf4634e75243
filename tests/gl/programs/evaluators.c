/* Evaluators (GL 1.5 §5.1), as the red book's bezcurve.c, bezsurf.c, bezmesh.c and
 * texturesurf.c use them: a Bézier curve by glEvalCoord1 and by glMapGrid1/glEvalMesh1 with its
 * control points; a Bézier patch as a grid of lines, as a lit mesh with automatic normals, and
 * with colours and texture coordinates from maps; glEvalPoint; glGetMap; the errors. */
#include "window.h"

#define CELL 96

static const GLfloat curve[4][3] = {
    {-4.0f, -4.0f, 0.0f}, {-2.0f, 4.0f, 0.0f}, {2.0f, -4.0f, 0.0f}, {4.0f, 4.0f, 0.0f}};

static GLfloat patch[4][4][3] = {
    {{-1.5f, -1.5f, 4.0f}, {-0.5f, -1.5f, 2.0f}, {0.5f, -1.5f, -1.0f}, {1.5f, -1.5f, 2.0f}},
    {{-1.5f, -0.5f, 1.0f}, {-0.5f, -0.5f, 3.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -1.0f}},
    {{-1.5f, 0.5f, 4.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 3.0f}, {1.5f, 0.5f, 4.0f}},
    {{-1.5f, 1.5f, -2.0f}, {-0.5f, 1.5f, -2.0f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -1.0f}}};

static const GLfloat colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}},
                                        {{0, 0, 1, 1}, {1, 1, 0, 1}}};
static const GLfloat texpts[2][2][2] = {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}};

static void cell(int i, int j, int ortho) {
  glViewport(i * CELL, j * CELL, CELL, CELL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (ortho)
    glOrtho(-5, 5, -5, 5, -5, 5);
  else
    gluPerspective(45, 1, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (!ortho) {
    gluLookAt(0, -6, 9, 0, 0, 0, 0, 0, 1);
    glRotatef(25, 0, 0, 1);
  }
}

void init(void) {
  static const GLfloat position[4] = {0, -1, 2, 0};
  static GLubyte checker[8 * 8 * 3];
  GLuint t;
  int i;
  /* No depth test: where the patch folds, its two layers lie within depth round-off of each
   * other, and which one shows would hang on the depth interpolation's last bits. */
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  for (i = 0; i < 8 * 8; ++i) {
    const int on = (i % 8 + i / 8) % 2;
    checker[3 * i] = (GLubyte)(on ? 230 : 30);
    checker[3 * i + 1] = (GLubyte)(on ? 180 : 90);
    checker[3 * i + 2] = (GLubyte)(on ? 60 : 200);
  }
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

void display(void) {
  GLfloat v[16];
  GLint order[2];
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* (0, 0): bezcurve.c — the curve by glEvalCoord1f, and its control points. */
  cell(0, 0, 1);
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glColor3f(1, 1, 1);
  glBegin(GL_LINE_STRIP);
  for (i = 0; i <= 30; i++) glEvalCoord1f((GLfloat)i / 30.0f);
  glEnd();
  glPointSize(5);
  glColor3f(1, 1, 0);
  glBegin(GL_POINTS);
  for (i = 0; i < 4; i++) glVertex3fv(&curve[i][0]);
  glEnd();
  glPointSize(1);

  /* (1, 0): the same by a grid, over part of the domain, and as points by glEvalPoint1. */
  cell(1, 0, 1);
  glColor3f(0.4f, 0.9f, 1);
  glMapGrid1f(20, 0.1f, 0.9f);
  glEvalMesh1(GL_LINE, 0, 20);
  glColor3f(1, 0.4f, 0.4f);
  glPointSize(3);
  glBegin(GL_POINTS);
  for (i = 0; i <= 20; i += 4) glEvalPoint1(i);
  glEnd();
  glPointSize(1);
  glDisable(GL_MAP1_VERTEX_3);

  /* (2, 0): bezsurf.c — the patch as a grid of lines. */
  cell(2, 0, 0);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2f(8, 0.0f, 1.0f, 8, 0.0f, 1.0f);
  glColor3f(1, 1, 1);
  glEvalMesh2(GL_LINE, 0, 8, 0, 8);

  /* (0, 1): bezmesh.c — lit, with automatic normals. */
  cell(0, 1, 0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_AUTO_NORMAL);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glMapGrid2f(12, 0.0f, 1.0f, 12, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 12, 0, 12);
  glDisable(GL_LIGHTING);
  glDisable(GL_AUTO_NORMAL);

  /* (1, 1): texturesurf.c — colours and texture coordinates from maps of their own. */
  cell(1, 1, 0);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &colors[0][0][0]);
  glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, &texpts[0][0][0]);
  glEnable(GL_MAP2_COLOR_4);
  glEnable(GL_MAP2_TEXTURE_COORD_2);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glMapGrid2f(10, 0.0f, 1.0f, 10, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 10, 0, 10);
  glDisable(GL_TEXTURE_2D);

  /* (2, 1): points of part of the grid, and one strip by glEvalCoord2. */
  cell(2, 1, 0);
  glDisable(GL_MAP2_TEXTURE_COORD_2);
  glPointSize(2);
  glEvalMesh2(GL_POINT, 2, 10, 0, 6);
  glPointSize(1);
  glDisable(GL_MAP2_COLOR_4);
  glColor3f(1, 1, 1);
  glBegin(GL_LINE_STRIP);
  for (i = 0; i <= 16; ++i) glEvalCoord2f((GLfloat)i / 16, 0.5f);
  glEnd();
  glDisable(GL_MAP2_VERTEX_3);

  /* The state and the errors. */
  glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
  glGetMapfv(GL_MAP2_VERTEX_3, GL_DOMAIN, v);
  printf("patch order %d x %d, domain %.1f %.1f %.1f %.1f\n", order[0], order[1], v[0], v[1],
         v[2], v[3]);
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, v);
  printf("curve control points: %.1f %.1f %.1f ... %.1f %.1f %.1f\n", v[0], v[1], v[2], v[9],
         v[10], v[11]);
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, order);
  glGetFloatv(GL_MAP1_GRID_DOMAIN, v);
  printf("grid 2 segments %d %d, grid 1 domain %.2f %.2f, auto normal %d\n", order[0], order[1],
         v[0], v[1], glIsEnabled(GL_AUTO_NORMAL));
  glEnable(GL_MAP2_VERTEX_4);
  {
    GLboolean b[3];
    glGetBooleanv(GL_MAP2_VERTEX_4, &b[0]);
    glGetBooleanv(GL_MAP2_VERTEX_3, &b[1]);
    glGetBooleanv(GL_MAP1_COLOR_4, &b[2]);
    printf("map enables: %d %d %d, through glIsEnabled %d\n", b[0], b[1], b[2],
           glIsEnabled(GL_MAP2_VERTEX_4));
  }
  glDisable(GL_MAP2_VERTEX_4);
  print_errors("state");
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, &curve[0][0]);
  print_errors("order 0");
  glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 4, &curve[0][0]);
  print_errors("empty domain");
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 4, &curve[0][0]);
  print_errors("stride below the dimension");
  glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
  print_errors("a 2D target for glMap1");
  glEvalMesh1(GL_FILL, 0, 4);
  print_errors("GL_FILL for a curve");
  glMapGrid1f(0, 0, 1);
  print_errors("a grid of 0");
}

int main(int argc, char** argv) {
  struct window w = {3 * CELL, 2 * CELL, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
