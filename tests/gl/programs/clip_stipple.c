/* User clip planes and stipples (GL 1.5 §2.12, §3.4.2, §3.5.2): a lit sphere cut by two
 * planes given under different modelview matrices, lines and points cut by a plane; line
 * stipples on lines, strips and loops with factors 1 to 3 (the pattern restarting at each
 * line of GL_LINES, running on along a strip); the red book's polygon stipple on a quad; the
 * state read back. */
#include <math.h>

#include "window.h"

#define W 256
#define H 192

static void sphere(float radius, int slices, int stacks) {
  int i, j;
  for (i = 0; i < stacks; ++i) {
    const float a0 = 3.14159265f * ((float)i / (float)stacks - 0.5f);
    const float a1 = 3.14159265f * ((float)(i + 1) / (float)stacks - 0.5f);
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= slices; ++j) {
      const float b = 2 * 3.14159265f * (float)j / (float)slices;
      /* Counter-clockwise seen from outside: the outside is the front. */
      glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
      glVertex3f(radius * cosf(a0) * cosf(b), radius * sinf(a0), radius * cosf(a0) * sinf(b));
      glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
      glVertex3f(radius * cosf(a1) * cosf(b), radius * sinf(a1), radius * cosf(a1) * sinf(b));
    }
    glEnd();
  }
}

/* The red book's fly (polygon.c). */
static const GLubyte fly[128] = {
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x80, 0x01, 0xC0, 0x06, 0xC0, 0x03, 0x60,
    0x04, 0x60, 0x06, 0x20, 0x04, 0x30, 0x0C, 0x20, 0x04, 0x18, 0x18, 0x20, 0x04, 0x0C, 0x30, 0x20,
    0x04, 0x06, 0x60, 0x20, 0x44, 0x03, 0xC0, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x66, 0x01, 0x80, 0x66, 0x33, 0x01, 0x80, 0xCC, 0x19, 0x81, 0x81, 0x98, 0x0C, 0xC1, 0x83, 0x30,
    0x07, 0xe1, 0x87, 0xe0, 0x03, 0x3f, 0xfc, 0xc0, 0x03, 0x31, 0x8c, 0xc0, 0x03, 0x33, 0xcc, 0xc0,
    0x06, 0x64, 0x26, 0x60, 0x0c, 0xcc, 0x33, 0x30, 0x18, 0xcc, 0x33, 0x18, 0x10, 0xc4, 0x23, 0x08,
    0x10, 0x63, 0xC6, 0x08, 0x10, 0x30, 0x0c, 0x08, 0x10, 0x18, 0x18, 0x08, 0x10, 0x00, 0x00, 0x08};

void init(void) {
  static const GLfloat light[4] = {1, 1, 2, 0};
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
}

void display(void) {
  static const GLdouble cut_x[4] = {1, 0.2, 0, 0.3}, cut_y[4] = {0, -1, 0, 0.5};
  static const GLdouble cut_line[4] = {-1, 1, 0, 0};
  GLdouble e[4];
  GLint v[2];
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* The sphere, cut: x + 0.2y ≥ −0.3 in the sphere's turned frame, y ≤ 0.5 in the eye's. */
  glViewport(0, 64, 128, 128);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 2, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -5);
  glClipPlane(GL_CLIP_PLANE1, cut_y);
  glRotatef(40, 0, 1, 0);
  glRotatef(20, 1, 0, 0);
  glClipPlane(GL_CLIP_PLANE0, cut_x);
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_CLIP_PLANE1);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); /* the inside shows through the cut */
  sphere(1.5f, 24, 16);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CLIP_PLANE1);
  glGetClipPlane(GL_CLIP_PLANE0, e);
  printf("plane 0 in eye space: %.3f %.3f %.3f %.3f\n", e[0], e[1], e[2], e[3]);
  glDisable(GL_CLIP_PLANE0);

  /* Lines and points cut by y ≥ x, window coordinates. */
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(140, 70, 0);
  glClipPlane(GL_CLIP_PLANE2, cut_line);
  glEnable(GL_CLIP_PLANE2);
  glColor3f(1, 0.8f, 0.2f);
  glBegin(GL_LINES);
  for (i = 0; i < 8; ++i) {
    glVertex2f((float)(i * 12), 0);
    glVertex2f((float)(i * 12 + 20), 100);
  }
  glEnd();
  glPointSize(3);
  glBegin(GL_POINTS);
  for (i = 0; i < 10; ++i) glVertex2f((float)(i * 10 + 5), 50);
  glEnd();
  glPointSize(1);
  glRasterPos2i(60, 10);
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, v);
  printf("raster position valid outside the plane: %d\n", v[0]);
  glDisable(GL_CLIP_PLANE2);
  glLoadIdentity();

  /* Line stipples. */
  glEnable(GL_LINE_STIPPLE);
  glColor3f(1, 1, 1);
  glLineStipple(1, 0x0F0F);
  glBegin(GL_LINES); /* each line restarts the pattern */
  glVertex2f(10.5f, 40.5f);
  glVertex2f(60.5f, 40.5f);
  glVertex2f(10.5f, 36.5f);
  glVertex2f(61.5f, 46.5f);
  glEnd();
  glLineStipple(2, 0x1C47);
  glBegin(GL_LINE_STRIP); /* the pattern runs on along the strip */
  glVertex2f(10.5f, 30.5f);
  glVertex2f(37.5f, 30.5f);
  glVertex2f(60.5f, 22.5f);
  glVertex2f(80.5f, 30.5f);
  glEnd();
  glLineStipple(3, 0xAAAA);
  glColor3f(0.4f, 1, 0.6f);
  /* Sides of no whole number of pixels: the counter grows by each side's length, and a length
   * a rounding error below a whole number would end on the other side of it. */
  glBegin(GL_LINE_LOOP);
  glVertex2f(10.25f, 5.25f);
  glVertex2f(100.6f, 5.25f);
  glVertex2f(100.6f, 18.7f);
  glVertex2f(10.25f, 18.7f);
  glEnd();
  glLineWidth(3);
  glLineStipple(1, 0x00FF);
  glBegin(GL_LINES);
  glVertex2f(10.25f, 55.5f);
  glVertex2f(110.25f, 60.5f);
  glEnd();
  glLineWidth(1);
  glDisable(GL_LINE_STIPPLE);

  /* The polygon stipple. */
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonStipple(fly);
  glColor3f(0.9f, 0.3f, 0.3f);
  glRectf(140, 120, 250, 185);
  glColor3f(0.3f, 0.4f, 0.9f);
  glBegin(GL_TRIANGLES); /* smooth, through the fragment state as any polygon */
  glVertex2f(150, 80);
  glColor3f(0.3f, 0.9f, 0.4f);
  glVertex2f(250, 90);
  glVertex2f(200, 118);
  glEnd();
  glDisable(GL_POLYGON_STIPPLE);
  {
    GLubyte back[128];
    glGetPolygonStipple(back);
    printf("stipple rows 8 and 31: %02x %02x %02x %02x, %02x %02x %02x %02x\n", back[32],
           back[33], back[34], back[35], back[124], back[125], back[126], back[127]);
  }
  glGetIntegerv(GL_LINE_STIPPLE_PATTERN, v);
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
  printf("line stipple 0x%04x repeat %d, polygon stipple on %d\n", v[0], v[1],
         glIsEnabled(GL_POLYGON_STIPPLE));
  glClipPlane(GL_CLIP_PLANE0 + 8, cut_x);
  print_errors("clip plane 8");
}

int main(int argc, char** argv) {
  struct window w = {W, H, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
