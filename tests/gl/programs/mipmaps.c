/* GLU's mipmap builders and image scaling (GLU 1.3 §3): gluBuild2DMipmaps from a power-of-two
 * image and from one that is not (scaled down to the largest powers of two first), viewed
 * minified under trilinear filtering; gluBuild1DMipmaps; gluBuild2DMipmapLevels; the levels
 * read back (those of scaled images by their sizes: GLU's sample implementation rounds its box
 * filter otherwise than Facet, within 2/255); the errors. */
#include <string.h>

#include "window.h"

#define SIZE 128

static GLuint tex[4];

static void print_size(const char* what, GLenum target, int level) {
  GLint w = 0, h = 0;
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
  printf("%s level %d: %d x %d\n", what, level, w, h);
}

static void print_texel(const char* what, GLenum target, int level, int x, int y) {
  static GLubyte pixels[128 * 128 * 4];
  GLint w = 0, h = 0;
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
  glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  printf("%s level %d: %d x %d, texel (%d, %d) = %d %d %d %d\n", what, level, w, h, x, y,
         pixels[4 * (y * w + x)], pixels[4 * (y * w + x) + 1], pixels[4 * (y * w + x) + 2],
         pixels[4 * (y * w + x) + 3]);
}

void init(void) {
  static GLubyte board[64 * 64 * 3], odd[100 * 60 * 4], ramp[50 * 3], out[7 * 5 * 3];
  static GLubyte big[16 * 16 * 3];
  int i;
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glGenTextures(4, tex);
  for (i = 0; i < 64 * 64; ++i) {
    const int x = i % 64, y = i / 64;
    board[3 * i] = (GLubyte)(((x / 4 + y / 4) % 2) ? 250 : 20);
    board[3 * i + 1] = (GLubyte)(x * 4);
    board[3 * i + 2] = (GLubyte)(y * 3 + 7);
  }
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  printf("build 64 x 64: %d\n",
         gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, board));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  print_texel("64 x 64", GL_TEXTURE_2D, 1, 3, 5);
  print_texel("64 x 64", GL_TEXTURE_2D, 4, 1, 2);
  print_texel("64 x 64", GL_TEXTURE_2D, 6, 0, 0);

  /* 100 × 60 RGBA with an odd row length: scaled to 64 × 32 first. */
  for (i = 0; i < 100 * 60; ++i) {
    const int x = i % 100, y = i / 100;
    odd[4 * i] = (GLubyte)(x * 2);
    odd[4 * i + 1] = (GLubyte)(((x / 5 + y / 5) % 2) ? 220 : 30);
    odd[4 * i + 2] = (GLubyte)(y * 4);
    odd[4 * i + 3] = 255;
  }
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  printf("build 100 x 60: %d\n",
         gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 100, 60, GL_RGBA, GL_UNSIGNED_BYTE, odd));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  print_size("100 x 60", GL_TEXTURE_2D, 0);
  print_size("100 x 60", GL_TEXTURE_2D, 7);

  /* 1D, and levels 2 to 4 of a 2D chain whose image is level 1. */
  for (i = 0; i < 50; ++i) {
    ramp[3 * i] = (GLubyte)(i * 5);
    ramp[3 * i + 1] = (GLubyte)(255 - i * 5);
    ramp[3 * i + 2] = (GLubyte)((i % 7) * 30);
  }
  glBindTexture(GL_TEXTURE_1D, tex[2]);
  printf("build 1D 50: %d\n",
         gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 50, GL_RGB, GL_UNSIGNED_BYTE, ramp));
  print_size("1D", GL_TEXTURE_1D, 0);
  print_size("1D", GL_TEXTURE_1D, 6);
  glBindTexture(GL_TEXTURE_2D, tex[3]);
  printf("build levels: %d\n", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB,
                                                      GL_UNSIGNED_BYTE, 1, 2, 4, board));
  print_texel("levels", GL_TEXTURE_2D, 2, 3, 3);
  print_texel("levels", GL_TEXTURE_2D, 4, 0, 1);
  {
    GLint w = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w);
    printf("levels: level 1 width %d (not built)\n", w);
  }

  /* gluScaleImage: 64 × 64 down to 32 × 32 and 16 × 16 (exact halvings), into 7 × 5. */
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  printf("scale: %d\n",
         gluScaleImage(GL_RGB, 64, 64, GL_UNSIGNED_BYTE, board, 16, 16, GL_UNSIGNED_BYTE, big));
  for (i = 0; i < 16 * 16; i += 37) printf("  %d %d %d\n", big[3 * i], big[3 * i + 1], big[3 * i + 2]);
  printf("scale to 7 x 5: %d\n",
         gluScaleImage(GL_RGB, 64, 64, GL_UNSIGNED_BYTE, board, 7, 5, GL_UNSIGNED_BYTE, out));
  for (i = 0; i < 7 * 5; i += 6) printf("  %d %d %d\n", out[3 * i], out[3 * i + 1], out[3 * i + 2]);

  printf("errors: %d %d %d (%s)\n",
         gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 0, 4, GL_RGB, GL_UNSIGNED_BYTE, board),
         gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_DOUBLE, GL_UNSIGNED_BYTE, board),
         gluScaleImage(GL_RGB, -1, 4, GL_UNSIGNED_BYTE, board, 4, 4, GL_UNSIGNED_BYTE, out),
         (const char*)gluErrorString(GLU_INVALID_VALUE));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void plane(GLuint t, float x) {
  glBindTexture(GL_TEXTURE_2D, t);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(x, -1, -1);
  glTexCoord2f(2, 0);
  glVertex3f(x + 1.8f, -1, -1);
  glTexCoord2f(2, 8);
  glVertex3f(x + 1.8f, -1, -30);
  glTexCoord2f(0, 8);
  glVertex3f(x, -1, -30);
  glEnd();
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50, 1, 0.5, 40);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  plane(tex[0], -1.9f);
  plane(tex[1], 0.1f);
  glDisable(GL_TEXTURE_2D);
  printf("GL error 0x%04x\n", glGetError());
}

int main(int argc, char** argv) {
  struct window w = {SIZE, SIZE, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
