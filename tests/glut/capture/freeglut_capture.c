/* The GLUT tests' reference runs: preloaded (LD_PRELOAD) into a program running on Debian's
 * freeglut and Mesa under Xvfb, this writes each frame the program presents where
 * FACET_GLUT_OUTPUT says (a binary PPM; a %d in the name numbers the frames from 1) and ends
 * the program (exit 0) after FACET_GLUT_FRAMES frames — what Facet's headless GLUT does, so
 * that the two runs' frames can be compared. A frame is read back with glReadPixels: a
 * double-buffered window's back buffer as glutSwapBuffers is called, a single-buffered one's
 * buffer at glFlush or glFinish (freeglut's glutSwapBuffers is a glFlush there). */
#define _GNU_SOURCE
#include <GL/glut.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int frames; /* presented so far */

static void* next(const char* name) {
  void* f = dlsym(RTLD_NEXT, name);
  if (f == NULL) {
    fprintf(stderr, "freeglut_capture: no %s to wrap\n", name);
    exit(3);
  }
  return f;
}

static void write_frame(GLenum buffer) {
  const char* pattern = getenv("FACET_GLUT_OUTPUT");
  const char* limit = getenv("FACET_GLUT_FRAMES");
  ++frames;
  if (pattern != NULL) {
    const int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char* pixels = malloc((size_t)w * (size_t)h * 3);
    char path[4096];
    const char* at = strstr(pattern, "%d");
    FILE* f;
    int y;
    if (at != NULL)
      snprintf(path, sizeof path, "%.*s%d%s", (int)(at - pattern), pattern, frames, at + 2);
    else
      snprintf(path, sizeof path, "%s", pattern);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(buffer);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    f = fopen(path, "wb");
    if (f == NULL || pixels == NULL) {
      fprintf(stderr, "freeglut_capture: cannot write %s\n", path);
      exit(3);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; --y) fwrite(pixels + (size_t)y * (size_t)w * 3, 3, (size_t)w, f);
    fclose(f);
    free(pixels);
  }
  if (limit != NULL && frames >= atoi(limit)) exit(0);
}

static int double_buffered(void) {
  GLboolean db = GL_FALSE;
  glGetBooleanv(GL_DOUBLEBUFFER, &db);
  return db == GL_TRUE;
}

void glutSwapBuffers(void) {
  static void (*real)(void);
  if (real == NULL) real = (void (*)(void))next("glutSwapBuffers");
  if (double_buffered()) write_frame(GL_BACK);
  real(); /* single-buffered: its glFlush, below, presents */
}

void glFlush(void) {
  static void (*real)(void);
  if (real == NULL) real = (void (*)(void))next("glFlush");
  real();
  if (!double_buffered() && glutGetWindow() != 0) write_frame(GL_FRONT);
}

void glFinish(void) {
  static void (*real)(void);
  if (real == NULL) real = (void (*)(void))next("glFinish");
  real();
  if (!double_buffered() && glutGetWindow() != 0) write_frame(GL_FRONT);
}
