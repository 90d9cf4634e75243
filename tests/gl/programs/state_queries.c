/* The state machine seen through glGet and glGetError: initial values, values after setting
 * them, the conversions between the glGet types, matrix stacks and their overflow and
 * underflow, and the errors of bad enums, bad values and calls between glBegin and glEnd —
 * each of which must leave the state as it was. Prints everything; the picture is a quad drawn
 * after the errors, with the state they did not change. */
#include "window.h"

static void print_ints(const char* name, GLenum pname, int n) {
  GLint v[16];
  int i;
  glGetIntegerv(pname, v);
  printf("%s:", name);
  for (i = 0; i < n; ++i) printf(" %d", v[i]);
  printf("\n");
}

static void print_floats(const char* name, GLenum pname, int n) {
  GLfloat v[16];
  int i;
  glGetFloatv(pname, v);
  printf("%s:", name);
  for (i = 0; i < n; ++i) printf(" %.5g", v[i]);
  printf("\n");
}

static void print_bools(const char* name, GLenum pname, int n) {
  GLboolean v[16];
  int i;
  glGetBooleanv(pname, v);
  printf("%s:", name);
  for (i = 0; i < n; ++i) printf(" %d", v[i]);
  printf("\n");
}

void display(void) {
  int i;
  print_errors("start");
  print_ints("viewport", GL_VIEWPORT, 4);
  print_ints("scissor box", GL_SCISSOR_BOX, 4);
  print_floats("current color", GL_CURRENT_COLOR, 4);
  print_floats("current normal", GL_CURRENT_NORMAL, 3);
  print_floats("texture coords", GL_CURRENT_TEXTURE_COORDS, 4);
  print_ints("matrix mode", GL_MATRIX_MODE, 1);
  print_ints("depth func", GL_DEPTH_FUNC, 1);
  print_bools("depth writemask", GL_DEPTH_WRITEMASK, 1);
  print_bools("color writemask", GL_COLOR_WRITEMASK, 4);
  print_ints("blend src/dst", GL_BLEND_SRC, 1);
  print_ints("blend dst", GL_BLEND_DST, 1);
  print_ints("cull face mode", GL_CULL_FACE_MODE, 1);
  print_ints("front face", GL_FRONT_FACE, 1);
  print_ints("polygon mode", GL_POLYGON_MODE, 2);
  print_ints("shade model", GL_SHADE_MODEL, 1);
  print_floats("point size", GL_POINT_SIZE, 1);
  print_floats("line width", GL_LINE_WIDTH, 1);
  print_ints("stencil func", GL_STENCIL_FUNC, 1);
  print_ints("stencil value mask", GL_STENCIL_VALUE_MASK, 1);
  print_ints("pack alignment", GL_PACK_ALIGNMENT, 1);
  print_ints("unpack alignment", GL_UNPACK_ALIGNMENT, 1);
  print_ints("modelview depth", GL_MODELVIEW_STACK_DEPTH, 1);
  print_ints("max modelview depth", GL_MAX_MODELVIEW_STACK_DEPTH, 1);
  print_ints("max lights", GL_MAX_LIGHTS, 1);
  print_ints("max clip planes", GL_MAX_CLIP_PLANES, 1);
  print_ints("max list nesting", GL_MAX_LIST_NESTING, 1);
  print_ints("depth bits", GL_DEPTH_BITS, 1);
  print_ints("stencil bits", GL_STENCIL_BITS, 1);
  print_ints("red bits", GL_RED_BITS, 1);
  print_bools("doublebuffer", GL_DOUBLEBUFFER, 1);
  printf("enabled: depth %d cull %d blend %d dither %d scissor %d\n", glIsEnabled(GL_DEPTH_TEST),
         glIsEnabled(GL_CULL_FACE), glIsEnabled(GL_BLEND), glIsEnabled(GL_DITHER),
         glIsEnabled(GL_SCISSOR_TEST));
  print_errors("queries");

  /* Set, then read back in every type. */
  glColor4f(0.25f, 0.5f, 1.0f, -1.0f);
  print_ints("color as ints", GL_CURRENT_COLOR, 4);
  print_bools("color as bools", GL_CURRENT_COLOR, 4);
  glColor4ub(255, 128, 0, 64);
  print_floats("color from bytes", GL_CURRENT_COLOR, 4);
  glColor3s(-32768, 0, 32767);
  print_floats("color from shorts", GL_CURRENT_COLOR, 3);
  glNormal3b(-128, 0, 127);
  print_floats("normal from bytes", GL_CURRENT_NORMAL, 3);
  glDepthRange(0.25, 2.0);
  print_floats("depth range (clamped)", GL_DEPTH_RANGE, 2);
  glDepthRange(0, 1);
  glClearColor(0.5f, 0.25f, 2.0f, -1.0f);
  print_floats("clear color", GL_COLOR_CLEAR_VALUE, 4);
  glClearColor(0, 0, 0, 0);
  glViewport(10, 20, 300, 200);
  print_ints("viewport set", GL_VIEWPORT, 4);
  glViewport(0, 0, 320, 240);
  glStencilMask(0x1F);
  print_ints("stencil writemask", GL_STENCIL_WRITEMASK, 1);
  glPolygonMode(GL_BACK, GL_LINE);
  print_ints("polygon mode set", GL_POLYGON_MODE, 2);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPointSize(2.5f);
  print_floats("point size set", GL_POINT_SIZE, 1);
  glPointSize(1);
  glMatrixMode(GL_PROJECTION);
  glTranslatef(1, 2, 3);
  glRotatef(90, 0, 0, 1);
  print_floats("projection", GL_PROJECTION_MATRIX, 16);
  print_floats("projection transposed", GL_TRANSPOSE_PROJECTION_MATRIX, 16);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glFrustum(-1, 1, -1, 1, 1, 10);
  print_floats("frustum", GL_MODELVIEW_MATRIX, 16);
  glLoadIdentity();
  glOrtho(-2, 2, -1, 1, -5, 5);
  print_floats("ortho", GL_MODELVIEW_MATRIX, 16);
  glLoadIdentity();
  print_errors("settings");

  /* Stacks. */
  for (i = 0; i < 40; ++i) glPushMatrix();
  print_errors("40 pushes");
  print_ints("modelview depth", GL_MODELVIEW_STACK_DEPTH, 1);
  for (i = 0; i < 40; ++i) glPopMatrix();
  print_errors("40 pops");
  print_ints("modelview depth", GL_MODELVIEW_STACK_DEPTH, 1);

  /* Bad arguments set an error and change nothing. */
  glEnable(0x1234);
  print_errors("glEnable(bad)");
  glDepthFunc(GL_LINE);
  print_errors("glDepthFunc(bad)");
  print_ints("depth func", GL_DEPTH_FUNC, 1);
  glBlendFunc(GL_SRC_ALPHA, GL_SRC_ALPHA_SATURATE);
  print_errors("glBlendFunc(dst saturate)");
  print_ints("blend dst", GL_BLEND_DST, 1);
  /* (Not GL_COLOR: the imaging subset's colour matrix, which Facet has and Mesa no longer.) */
  glMatrixMode(GL_TEXTURE_2D);
  print_errors("glMatrixMode(GL_TEXTURE_2D)");
  glViewport(0, 0, -1, 5);
  print_errors("glViewport(negative)");
  print_ints("viewport", GL_VIEWPORT, 4);
  glLineWidth(0);
  print_errors("glLineWidth(0)");
  glPointSize(-1);
  print_errors("glPointSize(-1)");
  glFrustum(-1, 1, -1, 1, 0, 10);
  print_errors("glFrustum(near 0)");
  glOrtho(1, 1, 0, 1, 0, 1);
  print_errors("glOrtho(left = right)");
  glClear(0x00100000);
  print_errors("glClear(bad bit)");
  glPixelStorei(GL_PACK_ALIGNMENT, 3);
  print_errors("glPixelStorei(alignment 3)");
  print_ints("pack alignment", GL_PACK_ALIGNMENT, 1);
  glGetIntegerv(0x9999, NULL);
  print_errors("glGetIntegerv(bad)");
  glCullFace(GL_LINE);
  glFrontFace(GL_FRONT);
  glShadeModel(GL_LINE);
  glPolygonMode(GL_LINE, GL_LINE);
  glStencilOp(GL_KEEP, GL_LINE, GL_KEEP);
  print_errors("five bad enums");
  glBegin(0x77);
  print_errors("glBegin(bad)");
  glEnd();
  print_errors("glEnd without glBegin");
  glPopMatrix();
  print_errors("glPopMatrix on one");

  /* Between glBegin and glEnd. */
  glBegin(GL_QUADS);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glBegin(GL_QUADS);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, -0.5f);
  glVertex2f(0.5f, 0.5f);
  glVertex2f(-0.5f, 0.5f);
  glEnd();
  print_errors("inside glBegin");
  print_ints("matrix mode", GL_MATRIX_MODE, 1);
  printf("depth test: %d\n", glIsEnabled(GL_DEPTH_TEST));
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {320, 240, 16, 8, 0};
  return run_window(argc, argv, w, NULL, display);
}
