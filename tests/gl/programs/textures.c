/* Texturing (GL 1.5 §3.8): a grid of quads, each a texture object under other state — the
 * filters magnified and minified, mipmaps given level by level, the wrap modes, the texture
 * functions, luminance, alpha and intensity textures, sized formats of fewer bits, a
 * sub-image, a 1D texture, an incomplete texture (texturing off) — then the state read back
 * with its errors. */
#include <string.h>

#include "window.h"

#define CELL 64

static GLuint names[16];

/* An n × n checkerboard of two colours, RGBA bytes. */
static void checker(GLubyte* out, int n, int square, const GLubyte a[4], const GLubyte b[4]) {
  int x, y, k;
  for (y = 0; y < n; ++y)
    for (x = 0; x < n; ++x)
      for (k = 0; k < 4; ++k) out[4 * (y * n + x) + k] = ((x / square + y / square) % 2) ? a[k] : b[k];
}

/* A w-pixel square at (x, y) with texture coordinates from (s0, t0) to (s1, t1). Sides of a
 * multiple of 16 pixels keep texel boundaries off pixel centres, where which texel NEAREST
 * takes would hang on the last bit of the interpolated coordinate. */
static void quad(float x, float y, float w, float s0, float t0, float s1, float t1) {
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1);
  glTexCoord2f(s0, t0);
  glVertex2f(x, y);
  glColor3f(1, 0.8f, 0.6f);
  glTexCoord2f(s1, t0);
  glVertex2f(x + w, y);
  glColor3f(0.6f, 0.8f, 1);
  glTexCoord2f(s1, t1);
  glVertex2f(x + w, y + w);
  glColor3f(0.9f, 0.9f, 0.5f);
  glTexCoord2f(s0, t1);
  glVertex2f(x, y + w);
  glEnd();
}

/* A 48-pixel square in the middle of cell (i, j). */
static void cell(int i, int j, float s0, float t0, float s1, float t1) {
  quad((float)(i * CELL + 8), (float)(j * CELL + 8), 48, s0, t0, s1, t1);
}

static void parameters(GLenum min, GLenum mag, GLenum wrap) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mag);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wrap);
}

void init(void) {
  static GLubyte board[64 * 64 * 4], small[8 * 8 * 4], level[32 * 32 * 4];
  static const GLubyte red[4] = {220, 40, 30, 255}, cream[4] = {250, 240, 200, 255};
  static const GLubyte blue[4] = {30, 60, 200, 128};
  static const GLubyte levels[7][4] = {{255, 0, 0, 255},   {0, 255, 0, 255}, {0, 0, 255, 255},
                                       {255, 255, 0, 255}, {0, 255, 255, 255},
                                       {255, 0, 255, 255}, {128, 128, 128, 255}};
  static GLubyte grey[16 * 16], grey_alpha[16 * 16 * 2], ramp[32 * 3];
  static const GLfloat border[4] = {0.1f, 0.7f, 0.2f, 1};
  int i, n;
  glClearColor(0.15f, 0.15f, 0.2f, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 4 * CELL, 0, 4 * CELL, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glGenTextures(16, names);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

  /* 0: an 8 × 8 checkerboard magnified, NEAREST; 1: the same LINEAR. */
  checker(small, 8, 1, red, cream);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, small);
  parameters(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, small);
  parameters(GL_LINEAR, GL_LINEAR, GL_REPEAT);

  /* 2: mipmap levels given one by one, each its own colour, minified by tiling. */
  glBindTexture(GL_TEXTURE_2D, names[2]);
  for (i = 0, n = 32; n >= 1; ++i, n /= 2) {
    int k;
    for (k = 0; k < n * n; ++k) memcpy(level + 4 * k, levels[i], 4);
    glTexImage2D(GL_TEXTURE_2D, i, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, level);
  }
  parameters(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT);

  /* 3: a 64 × 64 checkerboard minified, its mipmaps generated (GL_GENERATE_MIPMAP). */
  checker(board, 64, 4, blue, cream);
  glBindTexture(GL_TEXTURE_2D, names[3]);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, board);
  parameters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT);

  /* 4–7: the wrap modes, coordinates from −1 to 2 on a 4 × 4 board, LINEAR. */
  checker(small, 4, 1, red, cream);
  for (i = 0; i < 4; ++i) {
    static const GLenum wraps[4] = {GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP,
                                    GL_CLAMP_TO_BORDER};
    glBindTexture(GL_TEXTURE_2D, names[4 + i]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, small);
    parameters(GL_LINEAR, GL_LINEAR, wraps[i]);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  }

  /* 8: luminance, 9: luminance-alpha, 10: intensity, 11: alpha. */
  for (i = 0; i < 16 * 16; ++i) {
    grey[i] = (GLubyte)(((i % 16) * 16 + (i / 16) * 4) & 0xFF);
    grey_alpha[2 * i] = grey[i];
    grey_alpha[2 * i + 1] = (GLubyte)(255 - grey[i]);
  }
  glBindTexture(GL_TEXTURE_2D, names[8]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, grey);
  parameters(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, names[9]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 16, 16, 0, GL_LUMINANCE_ALPHA,
               GL_UNSIGNED_BYTE, grey_alpha);
  parameters(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, names[10]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, grey);
  parameters(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, names[11]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 16, 16, 0, GL_ALPHA, GL_UNSIGNED_BYTE, grey);
  parameters(GL_NEAREST, GL_NEAREST, GL_REPEAT);

  /* 12: RGB5 and RGBA4 keep fewer bits: a smooth ramp, and a sub-image over its middle. */
  for (i = 0; i < 16 * 16; ++i) {
    board[4 * i] = (GLubyte)((i % 16) * 17);
    board[4 * i + 1] = (GLubyte)((i / 16) * 17);
    board[4 * i + 2] = 100;
    board[4 * i + 3] = (GLubyte)(255 - (i % 16) * 9);
  }
  glBindTexture(GL_TEXTURE_2D, names[12]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, board);
  parameters(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  checker(small, 8, 2, red, blue);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, small);
  glBindTexture(GL_TEXTURE_2D, names[13]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA4, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, board);
  parameters(GL_NEAREST, GL_NEAREST, GL_REPEAT);

  /* 14: a 1D ramp. */
  for (i = 0; i < 32; ++i) {
    ramp[3 * i] = (GLubyte)(i * 8);
    ramp[3 * i + 1] = (GLubyte)(255 - i * 8);
    ramp[3 * i + 2] = (GLubyte)((i % 4) * 60);
  }
  glBindTexture(GL_TEXTURE_1D, names[14]);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);

  /* 15: incomplete: no mipmaps under the default minification filter. */
  glBindTexture(GL_TEXTURE_2D, names[15]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, small);
}

static void env(GLenum mode) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode);
}

void display(void) {
  static const GLfloat env_color[4] = {0.2f, 0.9f, 0.4f, 0.5f};
  GLint v[4];
  GLfloat f[4];
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);

  /* Row 0: magnified NEAREST (MODULATE) and LINEAR (REPLACE); levels; generated mipmaps. */
  glBindTexture(GL_TEXTURE_2D, names[0]);
  env(GL_MODULATE);
  cell(0, 0, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  env(GL_REPLACE);
  cell(1, 0, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[2]);
  cell(2, 0, 0, 0, 8, 5);
  glBindTexture(GL_TEXTURE_2D, names[3]);
  env(GL_MODULATE);
  cell(3, 0, 0, 0, 3, 6);

  /* Row 1: the wrap modes. */
  env(GL_REPLACE);
  glBindTexture(GL_TEXTURE_2D, names[4]);
  cell(0, 1, -1, -1, 2, 2);
  glBindTexture(GL_TEXTURE_2D, names[5]);
  cell(1, 1, -1, -1, 2, 2);
  glBindTexture(GL_TEXTURE_2D, names[6]);
  cell(2, 1, -1, -1, 2, 2);
  glBindTexture(GL_TEXTURE_2D, names[7]);
  cell(3, 1, -1, -1, 2, 2);

  /* Row 2: DECAL, BLEND, ADD on the RGBA board; BLEND on luminance-alpha. */
  glBindTexture(GL_TEXTURE_2D, names[0]);
  env(GL_DECAL);
  cell(0, 2, 0, 0, 2, 2);
  env(GL_BLEND);
  cell(1, 2, 0, 0, 2, 2);
  env(GL_ADD);
  cell(2, 2, 0, 0, 2, 2);
  glBindTexture(GL_TEXTURE_2D, names[9]);
  env(GL_BLEND);
  cell(3, 2, 0, 0, 1, 1);

  /* Row 3: luminance (MODULATE), intensity (BLEND), alpha (MODULATE), RGB5 with its
   * sub-image and RGBA4 side by side in one cell, then a 1D texture and an incomplete one. */
  glBindTexture(GL_TEXTURE_2D, names[8]);
  env(GL_MODULATE);
  cell(0, 3, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[10]);
  env(GL_BLEND);
  cell(1, 3, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[11]);
  env(GL_MODULATE);
  cell(2, 3, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[12]);
  env(GL_REPLACE);
  quad(3 * CELL, 3 * CELL, 32, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[13]);
  quad(3 * CELL + 32, 3 * CELL, 32, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[15]); /* incomplete: the quad's colours alone */
  quad(3 * CELL + 32, 3 * CELL + 32, 32, 0, 0, 1, 1);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_1D);
  glBindTexture(GL_TEXTURE_1D, names[14]);
  env(GL_MODULATE);
  quad(3 * CELL, 3 * CELL + 32, 32, 0, 0, 1, 1);
  glDisable(GL_TEXTURE_1D);

  /* The state, and errors. */
  glBindTexture(GL_TEXTURE_2D, names[12]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[1]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v[2]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v[3]);
  printf("rgb5 level 0: width %d format 0x%04x red %d alpha %d\n", v[0], v[1], v[2], v[3]);
  glBindTexture(GL_TEXTURE_2D, names[3]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 6, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v[1]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &v[2]);
  printf("generated level 6: width %d, min filter 0x%04x, generate %d\n", v[0], v[1], v[2]);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v[0]);
  printf("border %.2f %.2f %.2f %.2f, bound %d\n", f[0], f[1], f[2], f[3], v[0] == (GLint)names[3]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v[0]);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
  printf("env 0x%04x color %.2f %.2f %.2f %.2f\n", v[0], f[0], f[1], f[2], f[3]);
  printf("is texture: %d %d %d, enabled 2D %d 1D %d\n", glIsTexture(names[0]), glIsTexture(9999),
         glIsTexture(0), glIsEnabled(GL_TEXTURE_2D), glIsEnabled(GL_TEXTURE_1D));
  print_errors("queries");
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &v[1]);
  printf("proxy %d x %d\n", v[0], v[1]);
  print_errors("proxy");
  glTexImage2D(GL_TEXTURE_2D, 0, 77, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  print_errors("bad internal format");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  print_errors("negative width");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  print_errors("border 2");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, NULL);
  print_errors("packed type of other components");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_DOUBLE, NULL);
  print_errors("bad type");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 60, 60, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  print_errors("sub-image outside");
  glBindTexture(GL_TEXTURE_2D, names[4]);
  glTexSubImage2D(GL_TEXTURE_2D, 5, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  print_errors("sub-image of a missing level");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  print_errors("mipmapped magnification");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
  print_errors("bad wrap");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
  print_errors("negative base level");
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
  print_errors("bad env mode");
  glBindTexture(GL_TEXTURE_1D, names[4]);
  print_errors("bind to another target");
  glBindTexture(GL_TEXTURE_2D, 0);
  glDeleteTextures(1, &names[3]);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v[0]);
  printf("after delete: is texture %d, bound %d\n", glIsTexture(names[3]), v[0]);
  print_errors("end");
}

int main(int argc, char** argv) {
  struct window w = {4 * CELL, 4 * CELL, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
