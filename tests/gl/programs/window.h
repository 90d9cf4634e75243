/* The window of the GL test programs: an OSMesa context drawing into a client buffer of RGBA
 * bytes, standing in for GLUT's window until Facet's GLUT lands. After the program's init and
 * display functions have run, the buffer is written to the path in argv[1] as a binary PPM,
 * top row first; what the program prints to stdout is compared too. The same binary runs on
 * Mesa and, with LD_LIBRARY_PATH at Facet's drop-in libraries, on Facet (gl_programs_test.cpp). */
#ifndef FACET_TEST_GL_WINDOW_H
#define FACET_TEST_GL_WINDOW_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

struct window {
  int width, height;
  GLint depth_bits, stencil_bits, accum_bits;
};

static int write_ppm(const char* path, const GLubyte* rgba, int width, int height) {
  FILE* f = fopen(path, "wb");
  int x, y;
  if (f == NULL) return 0;
  fprintf(f, "P6\n%d %d\n255\n", width, height);
  for (y = height - 1; y >= 0; --y)
    for (x = 0; x < width; ++x) fwrite(rgba + 4 * (y * width + x), 1, 3, f);
  return fclose(f) == 0;
}

/* Runs init, then display, in a window of w's size and buffers; returns main's status. */
static int run_window(int argc, char** argv, struct window w, void (*init)(void),
                      void (*display)(void)) {
  OSMesaContext context;
  GLubyte* buffer;
  if (argc != 2) {
    fprintf(stderr, "usage: %s OUTPUT.ppm\n", argv[0]);
    return 2;
  }
  context = OSMesaCreateContextExt(OSMESA_RGBA, w.depth_bits, w.stencil_bits, w.accum_bits, NULL);
  buffer = calloc((size_t)w.width * (size_t)w.height, 4);
  if (context == NULL || buffer == NULL ||
      !OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, w.width, w.height)) {
    fprintf(stderr, "%s: no OSMesa context\n", argv[0]);
    return 1;
  }
  if (init) init();
  display();
  glFinish();
  if (!write_ppm(argv[1], buffer, w.width, w.height)) {
    fprintf(stderr, "%s: cannot write %s\n", argv[0], argv[1]);
    return 1;
  }
  OSMesaDestroyContext(context);
  free(buffer);
  return 0;
}

/* Prints every error GL has recorded since the last call, after `what`. */
static __attribute__((unused)) void print_errors(const char* what) {
  GLenum e;
  printf("%s:", what);
  while ((e = glGetError()) != GL_NO_ERROR) printf(" 0x%04x", e);
  printf("\n");
}

#endif
