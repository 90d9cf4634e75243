/* GLUT's fonts' metrics, printed: every bitmap font's height and every character's width,
 * string lengths (the longest line), where glutBitmapCharacter and glutBitmapString leave the
 * raster position (a newline goes back to the line's start and one line down); every stroke
 * font's height, widths (float and rounded) and lengths, and where glutStrokeCharacter and
 * glutStrokeString leave the modelview matrix. Then each bitmap string is drawn and read back:
 * its pixels must all lie in the box its metrics give (its length wide, a line above and below
 * the baseline), and some must be lit. The glyphs are each implementation's own; the numbers
 * are GLUT's. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

enum { kWidth = 400, kHeight = 200 };

static void* const bitmap_fonts[] = {GLUT_BITMAP_8_BY_13,        GLUT_BITMAP_9_BY_15,
                                     GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24,
                                     GLUT_BITMAP_HELVETICA_10,   GLUT_BITMAP_HELVETICA_12,
                                     GLUT_BITMAP_HELVETICA_18};
static void* const stroke_fonts[] = {GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN};
static const char* const strings[] = {"", "GLUT", "Hello, world!", "two\nlines", "\nlonger\nab\n",
                                      "caf\xe9 \xa9 \xff"};

static void raster_position(void) {
  GLfloat p[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  printf(" raster %.1f %.1f", p[0], p[1]);
}

static void modelview_translation(void) {
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  printf(" at %.3f %.3f", m[12], m[13]);
}

static void bitmap_metrics(void) {
  for (int f = 0; f < 7; ++f) {
    void* font = bitmap_fonts[f];
    printf("bitmap %d height %d\n widths", f, glutBitmapHeight(font));
    for (int c = -1; c <= 256; ++c) printf(" %d", glutBitmapWidth(font, c));
    printf("\n");
    for (size_t s = 0; s < sizeof strings / sizeof strings[0]; ++s) {
      const unsigned char* text = (const unsigned char*)strings[s];
      printf(" length %d", glutBitmapLength(font, text));
      glRasterPos2i(20, 150);
      glutBitmapString(font, text);
      raster_position();
      printf("\n");
    }
    glRasterPos2i(20, 150);
    glutBitmapCharacter(font, 'W');
    glutBitmapCharacter(font, 0); /* nothing: out of range */
    glutBitmapCharacter(font, 300);
    raster_position();
    printf("\n");
  }
}

static void stroke_metrics(void) {
  for (int f = 0; f < 2; ++f) {
    void* font = stroke_fonts[f];
    printf("stroke %d height %.3f\n widths", f, glutStrokeHeight(font));
    for (int c = -1; c <= 128; ++c)
      printf(" %.3f/%d", glutStrokeWidthf(font, c), glutStrokeWidth(font, c));
    printf("\n");
    for (size_t s = 0; s < sizeof strings / sizeof strings[0]; ++s) {
      const unsigned char* text = (const unsigned char*)strings[s];
      printf(" length %.3f/%d", glutStrokeLengthf(font, text), glutStrokeLength(font, text));
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glutStrokeString(font, text);
      modelview_translation();
      printf("\n");
    }
    glLoadIdentity();
    glutStrokeCharacter(font, 'W');
    glutStrokeCharacter(font, 200); /* nothing: past the font */
    modelview_translation();
    printf("\n");
  }
  glLoadIdentity();
}

/* Draws `text` at (x, y) and reports whether its lit pixels lie in its box. */
static void bitmap_drawn(void* font, const char* text, int x, int y) {
  static GLubyte pixels[kWidth * kHeight * 3];
  glClear(GL_COLOR_BUFFER_BIT);
  glRasterPos2i(x, y);
  glutBitmapString(font, (const unsigned char*)text);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGB, GL_UNSIGNED_BYTE, pixels);
  const int w = glutBitmapLength(font, (const unsigned char*)text), h = glutBitmapHeight(font);
  int inside = 0, outside = 0;
  for (int py = 0; py < kHeight; ++py)
    for (int px = 0; px < kWidth; ++px) {
      if (pixels[(py * kWidth + px) * 3] == 0) continue;
      if (px >= x && px < x + w && py >= y - h && py < y + h)
        ++inside;
      else
        ++outside;
    }
  printf(" drawn: %s, %s", inside > 0 ? "some lit" : "none lit",
         outside == 0 ? "none outside its box" : "some outside its box");
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  bitmap_metrics();
  stroke_metrics();
  for (int f = 0; f < 7; ++f) {
    printf("bitmap %d", f);
    bitmap_drawn(bitmap_fonts[f], "Quick fox, jumpy dog: 42 {x}", 10, 100);
    printf("\n");
  }
  printf("join dots %d", glutGet(GLUT_STROKE_FONT_DRAW_JOIN_DOTS));
  glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 1);
  printf(" then %d\n", glutGet(GLUT_STROKE_FONT_DRAW_JOIN_DOTS));
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
  glutInitWindowSize(kWidth, kHeight);
  glutCreateWindow("font metrics");
  glutDisplayFunc(display);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, kWidth, 0, kHeight, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glutMainLoop();
  return 0;
}
