/* Pixels (GL 1.5 §2.13, §3.6–3.7, §4.3.3): the raster position and glWindowPos; bitmaps (a
 * letter, as the red book draws it, its colour fixed at glRasterPos, advancing); glDrawPixels
 * of colour images in several formats and types, zoomed and flipped, through the pixel
 * transfer's scale, bias and maps, blended; a depth image that hides what is drawn behind it;
 * a stencil image that masks a later draw; glCopyPixels; and the state read back. */
#define GL_GLEXT_PROTOTYPES
#include "window.h"

#define W 256
#define H 192

/* The red book's F, 10 × 12, bottom row first. */
static const GLubyte letter_f[24] = {0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00,
                                     0xc0, 0x00, 0xff, 0x00, 0xff, 0x00, 0xc0, 0x00,
                                     0xc0, 0x00, 0xc0, 0x00, 0xff, 0xc0, 0xff, 0xc0};

void init(void) {
  glClearColor(0.2f, 0.2f, 0.25f, 1);
  glClearStencil(0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void display(void) {
  static GLubyte rgb[16 * 16 * 3], rg[16 * 16 * 3], rgba[16 * 16 * 4], grey[16 * 16];
  static GLushort packed[16 * 16];
  static GLfloat depths[32 * 32];
  static GLubyte stencil[32 * 32];
  static GLubyte read[4 * 4 * 3];
  static const GLfloat invert[2] = {1, 0}, identity[2] = {0, 1};
  GLfloat f[4];
  GLint v[4];
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  for (i = 0; i < 16 * 16; ++i) {
    const int x = i % 16, y = i / 16;
    rgb[3 * i] = (GLubyte)(x * 16);
    rgb[3 * i + 1] = (GLubyte)(y * 16);
    rgb[3 * i + 2] = (GLubyte)((x ^ y) * 16);
    rg[3 * i] = rgb[3 * i];
    rg[3 * i + 1] = rgb[3 * i + 1];
    rg[3 * i + 2] = 0;
    rgba[4 * i] = 250;
    rgba[4 * i + 1] = (GLubyte)(x * 16);
    rgba[4 * i + 2] = 40;
    rgba[4 * i + 3] = (GLubyte)(y * 16);
    grey[i] = (GLubyte)((x + y) * 8);
    packed[i] = (GLushort)(((x * 2) << 11) | ((y * 4) << 5) | 16);
  }

  /* Bitmaps: the colour is the one at glRasterPos; each advances the position. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1, 1, 0);
  glRasterPos2i(10, 170);
  glColor3f(0, 0, 1); /* too late for the bitmaps below */
  for (i = 0; i < 5; ++i) glBitmap(10, 12, 0, 0, 12, 0, letter_f);
  glColor3f(0, 1, 1);
  glRasterPos2f(80.5f, 170.25f);
  glBitmap(10, 12, 2.0f, 1.0f, 11, 2, letter_f);
  glBitmap(10, 12, 2.0f, 1.0f, 11, 2, letter_f);
  glWindowPos2i(120, 172);
  glBitmap(10, 12, 0, 0, 0, 0, letter_f);
  /* An invalid raster position draws nothing and does not move. */
  glRasterPos3f(160, 170, 5);
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, (GLboolean*)v);
  printf("valid after z = 5: %d\n", ((GLboolean*)v)[0]);
  glBitmap(10, 12, 0, 0, 0, 0, letter_f);

  /* Colour images: RGB bytes, zoomed 2× and flipped; luminance; 5-6-5; RGBA blended. */
  glRasterPos2i(10, 120);
  glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  glPixelZoom(2, 2);
  glRasterPos2i(30, 120);
  glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  glPixelZoom(-1.4f, -1); /* zooms that put no pixel centre on a boundary */
  glRasterPos2i(100, 152);
  glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  glPixelZoom(1, 1);
  glRasterPos2i(110, 120);
  glDrawPixels(16, 16, GL_LUMINANCE, GL_UNSIGNED_BYTE, grey);
  glRasterPos2i(130, 120);
  glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, packed);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glRasterPos2i(150, 120);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glDisable(GL_BLEND);
  /* Pixel transfer: scale and bias, then the maps (red inverted, the others thresholds) on an
   * image without blue, the bias off: Mesa 22 leaves the blue and alpha maps out. */
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_BLUE_BIAS, 0.25f);
  glRasterPos2i(170, 120);
  glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, invert);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, identity);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, identity);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, identity);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelTransferf(GL_BLUE_BIAS, 0);
  glRasterPos2i(190, 120);
  glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, rg);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_BLUE_BIAS, 0);
  glReadPixels(192, 122, 4, 1, GL_RGB, GL_UNSIGNED_BYTE, read);
  printf("read back: %d %d %d\n", read[0], read[1], read[2]);

  /* Depth: an image at depth 0.25 in front of a quad at 0.5 (z = 0), then the quad drawn. */
  glEnable(GL_DEPTH_TEST);
  for (i = 0; i < 32 * 32; ++i) depths[i] = (i % 32 < 16) ? 0.25f : 0.75f;
  glColor3f(1, 0.5f, 0);
  glRasterPos2i(20, 60);
  glDrawPixels(32, 32, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  glColor3f(0.3f, 0.9f, 0.3f);
  glRecti(10, 50, 60, 100);
  glDisable(GL_DEPTH_TEST);

  /* Stencil: a ring of ones, then a quad drawn where the stencil is 1. */
  for (i = 0; i < 32 * 32; ++i) {
    const int x = i % 32 - 16, y = i / 32 - 16;
    stencil[i] = (GLubyte)(x * x + y * y < 200 && x * x + y * y > 60);
  }
  glRasterPos2i(80, 60);
  glDrawPixels(32, 32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glColor3f(0.9f, 0.2f, 0.6f);
  glRecti(70, 50, 120, 100);
  glDisable(GL_STENCIL_TEST);

  /* glCopyPixels: the zoomed image copied, then zoomed down. */
  glRasterPos2i(140, 10);
  glCopyPixels(30, 120, 32, 32, GL_COLOR);
  glPixelZoom(0.5f, 0.6f);
  glRasterPos2f(180.3f, 10.0f);
  glCopyPixels(30, 120, 32, 32, GL_COLOR);
  glPixelZoom(1, 1);

  /* The state. */
  glColor3f(0.5f, 0.25f, 1);
  glRasterPos3f(12.5f, 20.25f, 0.5f);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
  printf("raster %.3f %.3f %.3f %.3f\n", f[0], f[1], f[2], f[3]);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, f);
  printf("raster colour %.3f %.3f %.3f %.3f\n", f[0], f[1], f[2], f[3]);
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, f);
  printf("distance %.3f\n", f[0]);
  glBitmap(0, 0, 0, 0, 7, 3, NULL);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
  printf("after a move: %.3f %.3f\n", f[0], f[1]);
  glPixelZoom(2, 3);
  glGetFloatv(GL_ZOOM_Y, f);
  glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, v);
  printf("zoom y %.1f, map size %d\n", f[0], v[0]);
  print_errors("state");
  glDrawPixels(-1, 4, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  print_errors("negative width");
  glDrawPixels(4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, packed);
  print_errors("4-4-4-4 for RGB");
  glDrawPixels(4, 4, GL_DOUBLE, GL_UNSIGNED_BYTE, rgb);
  print_errors("bad format");
  glCopyPixels(0, 0, 4, 4, GL_RGB);
  print_errors("bad copy type");
  glBitmap(-1, 4, 0, 0, 0, 0, letter_f);
  print_errors("negative bitmap");
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, invert);
  print_errors("index map of 3");
  glPixelTransferi(GL_TEXTURE_2D, 1);
  print_errors("bad transfer");
}

int main(int argc, char** argv) {
  struct window w = {W, H, 24, 8, 0};
  return run_window(argc, argv, w, init, display);
}
