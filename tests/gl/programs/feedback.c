/* Feedback (GL 1.5 §5.3), as the red book's feedback.c uses it: a line strip, points and a
 * pass-through marker in GL_3D_COLOR feedback, printed token by token; then polygons (one cut by
 * the view volume, one culled), a lit point, texture coordinates,
 * the raster position's tokens for a bitmap, an image and a copy, each buffer type, and an
 * overflowing buffer; the errors. The scene is drawn too. */
#include "window.h"

static GLfloat buffer[1024];

static void print_buffer(const char* what, GLint size, int values_per_vertex) {
  GLint i = 0;
  printf("%s: %d values\n", what, size);
  while (i < size) {
    const GLint token = (GLint)buffer[i++];
    int n = 0, k, j;
    switch (token) {
      case GL_PASS_THROUGH_TOKEN:
        printf("  pass through %.2f\n", buffer[i++]);
        continue;
      case GL_POINT_TOKEN:
        printf("  point");
        n = 1;
        break;
      case GL_LINE_TOKEN:
        printf("  line");
        n = 2;
        break;
      case GL_LINE_RESET_TOKEN:
        printf("  line reset");
        n = 2;
        break;
      case GL_POLYGON_TOKEN:
        n = (int)buffer[i++];
        printf("  polygon of %d", n);
        break;
      case GL_BITMAP_TOKEN:
        printf("  bitmap");
        n = 1;
        break;
      case GL_DRAW_PIXEL_TOKEN:
        printf("  draw pixel");
        n = 1;
        break;
      case GL_COPY_PIXEL_TOKEN:
        printf("  copy pixel");
        n = 1;
        break;
      default:
        printf("  token %d?\n", token);
        return;
    }
    for (k = 0; k < n; ++k) {
      printf(" (");
      for (j = 0; j < values_per_vertex; ++j)
        printf(j ? " %.2f" : "%.2f", buffer[i++]);
      printf(")");
    }
    printf("\n");
  }
}

/* The red book's drawGeometry. */
static void draw_geometry(GLenum mode) {
  int i;
  glBegin(GL_LINE_STRIP);
  glNormal3f(0.0, 0.0, 1.0);
  glVertex3f(30.0, 30.0, 0.0);
  glVertex3f(50.0, 60.0, 0.0);
  glVertex3f(70.0, 40.0, 0.0);
  glEnd();
  if (mode == GL_FEEDBACK) glPassThrough(1.0);
  glBegin(GL_POINTS);
  glVertex3f(-100.0, -100.0, -100.0); /* will be clipped */
  glEnd();
  if (mode == GL_FEEDBACK) glPassThrough(2.0);
  glBegin(GL_POINTS);
  for (i = 0; i < 3; ++i) glVertex3f(50.0f + 10.0f * i, 50.0f, 0.0);
  glEnd();
}

void init(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 100, 0, 100, -1, 1);
  glMatrixMode(GL_MODELVIEW);
}

void display(void) {
  static const GLubyte dot[1] = {0x80};
  static const GLubyte rgb[4 * 3] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  GLint size, v[2];
  glClear(GL_COLOR_BUFFER_BIT);
  draw_geometry(GL_RENDER);

  glFeedbackBuffer(1024, GL_3D_COLOR, buffer);
  glRenderMode(GL_FEEDBACK);
  draw_geometry(GL_FEEDBACK);
  size = glRenderMode(GL_RENDER);
  print_buffer("the red book's", size, 7);

  /* Polygons, unlit: a triangle cut by the left edge of the view, a culled one, a quad. */
  glDisable(GL_LIGHTING);
  glFeedbackBuffer(1024, GL_2D, buffer);
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, v);
  printf("buffer type 0x%04x\n", v[0]);
  glRenderMode(GL_FEEDBACK);
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);
  glVertex2f(-20, 10);
  glVertex2f(40, 10);
  glVertex2f(10, 50);
  glVertex2f(60, 60); /* clockwise: culled */
  glVertex2f(70, 90);
  glVertex2f(90, 60);
  glEnd();
  glDisable(GL_CULL_FACE);
  glBegin(GL_QUADS); /* (Mesa's glRect is a quad, Facet's the polygon GL defines it as: their
                      * triangles differ in feedback.) */
  glVertex2f(70, 10);
  glVertex2f(90, 10);
  glVertex2f(90, 30);
  glVertex2f(70, 30);
  glEnd();
  size = glRenderMode(GL_RENDER);
  print_buffer("polygons", size, 2);

  /* Texture coordinates and colours, in 4D. (Through a texture matrix GL transforms them, and
   * Facet reports them transformed; Mesa 22 reports a disabled unit's as they were given.) */
  glFeedbackBuffer(1024, GL_4D_COLOR_TEXTURE, buffer);
  glRenderMode(GL_FEEDBACK);
  glColor4f(0.25f, 0.5f, 0.75f, 1);
  glBegin(GL_POINTS);
  glTexCoord2f(0.25f, 0.5f);
  glVertex2f(20, 80);
  glEnd();
  /* The raster position's tokens. */
  glRasterPos2f(10.5f, 20.5f);
  glBitmap(1, 1, 0, 0, 5, 0, dot);
  glDrawPixels(2, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  glCopyPixels(0, 0, 4, 4, GL_COLOR);
  size = glRenderMode(GL_RENDER);
  print_buffer("texture, raster", size, 12);

  /* Too small a buffer. */
  glFeedbackBuffer(5, GL_3D, buffer);
  glRenderMode(GL_FEEDBACK);
  glRectf(10, 10, 20, 20);
  printf("overflowed: %d\n", glRenderMode(GL_RENDER));

  glFeedbackBuffer(16, GL_RGB, buffer);
  print_errors("bad type");
  glFeedbackBuffer(-1, GL_2D, buffer);
  print_errors("negative size");
  glFeedbackBuffer(16, GL_2D, buffer);
  glRenderMode(GL_FEEDBACK);
  glFeedbackBuffer(16, GL_2D, buffer);
  print_errors("buffer in feedback mode");
  glRenderMode(GL_RENDER);
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, v);
  printf("buffer size %d\n", v[0]);
  print_errors("end");
}

int main(int argc, char** argv) {
  struct window w = {100, 100, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
