/* What a program gives the fragment operations and the clipper besides colours, in four cells:
 * gl_FragDepth (a ramp crossing a flat square under GL_LESS, out-of-range depths clamped, a
 * discard beside it); two-sided colours from a program (gl_FrontColor and gl_BackColor with
 * GL_VERTEX_PROGRAM_TWO_SIDE on, and off); user clip planes against gl_ClipVertex, set apart
 * from the position so that clipping it differs from clipping gl_Position; and GLSL 1.30's
 * gl_ClipDistance, two distances per vertex of a fan. */
#include <math.h>

#include "shaders.h"
#include "window.h"

static GLuint depth_program, flat_program, two_sided, clip_vertex, clip_distance;

static const char* depth_vs =
    "void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; }\n";
/* The depth runs from −0.25 at the cell's left to 1.25 at its right (clamped to [0, 1]); a
 * disc in the middle is discarded. */
static const char* depth_fs =
    "void main() {\n"
    "  vec2 p = gl_FragCoord.xy;\n"
    "  if (length(p - vec2(100.0, 150.0)) < 20.0) discard;\n"
    "  gl_FragDepth = -0.25 + 1.5 * (p.x / 200.0);\n"
    "  gl_FragColor = gl_Color;\n"
    "}\n";
static const char* flat_fs = "void main() { gl_FragColor = gl_Color; }\n";

static const char* two_sided_vs =
    "void main() {\n"
    "  gl_Position = ftransform();\n"
    "  gl_FrontColor = vec4(0.9, 0.3, 0.2, 1.0) * gl_Color;\n"
    "  gl_BackColor = vec4(0.2, 0.4, 0.9, 1.0) * gl_Color;\n"
    "  gl_FrontSecondaryColor = vec4(0.0, 0.3, 0.0, 1.0);\n"
    "  gl_BackSecondaryColor = vec4(0.3, 0.0, 0.3, 1.0);\n"
    "}\n";
static const char* two_sided_fs =
    "void main() { gl_FragColor = gl_Color + gl_SecondaryColor; }\n";

/* The clip vertex a little right of the eye position: the planes cut the shape there. */
static const char* clip_vertex_vs =
    "void main() {\n"
    "  gl_Position = ftransform();\n"
    "  gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex + vec4(0.25, 0.0, 0.0, 0.0);\n"
    "  gl_FrontColor = gl_Color;\n"
    "}\n";

static const char* clip_distance_vs =
    "#version 130\n"
    "in vec2 position;\n"
    "out vec3 color;\n"
    "void main() {\n"
    "  gl_Position = vec4(position, 0.0, 1.0);\n"
    "  gl_ClipDistance[0] = 0.55 - dot(position, position);\n"
    "  gl_ClipDistance[1] = position.y + 0.3 * position.x + 0.4;\n"
    "  color = vec3(0.5 + 0.5 * position, 0.6);\n"
    "}\n";
static const char* clip_distance_fs =
    "#version 130\n"
    "in vec3 color;\n"
    "out vec4 frag;\n"
    "void main() { frag = vec4(color, 1.0); }\n";

void init(void) {
  GLint n = 0;
  depth_program = program(depth_vs, depth_fs);
  flat_program = program(depth_vs, flat_fs);
  two_sided = program(two_sided_vs, two_sided_fs);
  clip_vertex = program(clip_vertex_vs, flat_fs);
  clip_distance = program(clip_distance_vs, clip_distance_fs);
  glBindAttribLocation(clip_distance, 0, "position");
  glLinkProgram(clip_distance);
  glGetIntegerv(GL_MAX_CLIP_DISTANCES, &n);
  printf("clip distances: %d\n", n >= 6);
  printf("two side: %d\n", glIsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE));
  print_errors("init");
}

static void cell(int k) {
  glViewport((k % 2) * 200, (k / 2) * 200, 200, 200);
}

static void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

void display(void) {
  int i;
  GLfloat fan[2 * 18];
  const GLdouble plane0[4] = {1, 0, 0, 0}, plane1[4] = {-0.4, -1, 0, 0.5};
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* Depth: the flat square at depth 0.5, then the ramp over it (drawn at depth 0, which its
   * gl_FragDepth replaces); the ramp wins where its depth is below 0.5. Then the ramp again
   * over an empty strip, where the clamp decides nothing, and a flat strip behind at 0.95. */
  cell(0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(flat_program);
  glColor3f(0.2f, 0.7f, 0.3f);
  quad(-0.9f, 0.0f, 0.9f, 0.9f, 0.0f); /* depth 0.5 */
  glColor3f(0.9f, 0.9f, 0.9f);
  quad(-0.9f, -0.9f, 0.9f, -0.5f, -0.9f); /* depth 0.95 */
  glUseProgram(depth_program);
  glColor3f(0.9f, 0.4f, 0.1f);
  quad(-1.0f, -0.3f, 1.0f, 0.6f, 1.0f);
  quad(-1.0f, -0.8f, 1.0f, -0.6f, 1.0f);
  glDisable(GL_DEPTH_TEST);

  /* Two-sided colours: a counterclockwise (front) and a clockwise (back) triangle with the
   * program's two sides, then the same with GL_VERTEX_PROGRAM_TWO_SIDE off. */
  cell(1);
  glUseProgram(two_sided);
  glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
  for (i = 0; i < 2; ++i) {
    const GLfloat y = i == 0 ? 0.1f : -0.8f;
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex2f(-0.9f, y);
    glColor3f(0.5f, 1, 1);
    glVertex2f(-0.1f, y);
    glVertex2f(-0.5f, y + 0.7f);
    glColor3f(1, 1, 1);
    glVertex2f(0.1f, y);
    glColor3f(1, 0.5f, 1);
    glVertex2f(0.5f, y + 0.7f);
    glVertex2f(0.9f, y);
    glEnd();
    glDisable(GL_VERTEX_PROGRAM_TWO_SIDE);
  }

  /* gl_ClipVertex: planes in eye space (under a rotation), against the moved clip vertex. */
  cell(2);
  glUseProgram(clip_vertex);
  glPushMatrix();
  glRotatef(20, 0, 0, 1);
  glClipPlane(GL_CLIP_PLANE0, plane0);
  glPopMatrix();
  glClipPlane(GL_CLIP_PLANE1, plane1);
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_CLIP_PLANE1);
  glRotatef(-10, 0, 0, 1);
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.8f, 0.2f);
  glVertex2f(-0.8f, -0.8f);
  glColor3f(0.2f, 0.8f, 0.9f);
  glVertex2f(0.8f, -0.7f);
  glColor3f(0.8f, 0.2f, 0.9f);
  glVertex2f(0.1f, 0.85f);
  glEnd();
  /* Points and lines are clipped by the same distances. */
  glColor3f(1, 1, 1);
  glBegin(GL_LINES);
  glVertex2f(-0.9f, 0.9f);
  glVertex2f(0.9f, -0.2f);
  glEnd();
  glPointSize(3);
  glBegin(GL_POINTS);
  for (i = 0; i < 10; ++i) glVertex2f(-0.9f + 0.2f * (GLfloat)i, -0.9f);
  glEnd();
  glLoadIdentity();
  glDisable(GL_CLIP_PLANE1);

  /* gl_ClipDistance: distance 0 a disc (linear between the fan's vertices), distance 1 a
   * slanted line; GL_CLIP_DISTANCE0 and 1 are GL_CLIP_PLANE0 and 1. */
  cell(3);
  glUseProgram(clip_distance);
  fan[0] = 0;
  fan[1] = 0;
  for (i = 1; i < 18; ++i) {
    const double a = 6.283185307179586 * (double)(i - 1) / 16.0;
    fan[2 * i] = (GLfloat)(0.95 * cos(a));
    fan[2 * i + 1] = (GLfloat)(0.95 * sin(a));
  }
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, fan);
  glEnable(GL_CLIP_DISTANCE1);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 18);
  glDisableVertexAttribArray(0);
  glDisable(GL_CLIP_DISTANCE0);
  glDisable(GL_CLIP_DISTANCE1);
  glUseProgram(0);
  print_errors("display");
}

int main(int argc, char** argv) {
  struct window w = {400, 400, 24, 8, 0};
  return run_window(argc, argv, w, init, display);
}
