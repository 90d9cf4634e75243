/* Vertex arrays and buffer objects: client arrays drawn with glDrawArrays, interleaved arrays,
 * glDrawElements with each index type, glDrawRangeElements, glMultiDrawArrays, glArrayElement
 * between glBegin and glEnd, arrays in buffer objects (glBufferData, glBufferSubData,
 * glMapBuffer) with their indices in an element buffer, a display list that keeps the arrays'
 * values from when it was compiled, and the errors of bad pointers and draws. */
#define GL_GLEXT_PROTOTYPES /* gl.h then declares GL 1.5's buffer objects */
#include <math.h>

#include "window.h"

static GLfloat tri_v[] = {10, 10, 90, 20, 40, 90, 100, 10, 180, 30, 120, 95};
static GLfloat tri_c[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1};

struct cv { GLubyte r, g, b, a; GLfloat x, y, z; };
static struct cv quad[] = {{255, 0, 0, 255, 200, 10, 0}, {0, 255, 0, 255, 290, 10, 0},
                           {0, 0, 255, 255, 290, 90, 0}, {255, 255, 255, 255, 200, 90, 0}};

static GLfloat fan_v[14];
static GLfloat fan_c[21];

void init(void) {
  int i;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, 400, 0, 300);
  glMatrixMode(GL_MODELVIEW);
  for (i = 0; i < 7; ++i) {
    float a = 6.2831853f * (float)i / 6.0f;
    fan_v[2 * i] = i == 0 ? 350.0f : 350.0f + 40.0f * cosf(a - 6.2831853f / 6.0f);
    fan_v[2 * i + 1] = i == 0 ? 50.0f : 50.0f + 40.0f * sinf(a - 6.2831853f / 6.0f);
    fan_c[3 * i] = (float)(i & 1);
    fan_c[3 * i + 1] = (float)((i >> 1) & 1);
    fan_c[3 * i + 2] = (float)((i >> 2) & 1);
  }
}

void display(void) {
  GLubyte ub[] = {0, 1, 2, 3, 4, 5, 6, 1};
  GLushort us[] = {3, 4, 5};
  GLuint ui[] = {0, 2, 1};
  GLint firsts[] = {0, 3};
  GLsizei counts[] = {3, 3};
  GLuint buffers[2], list;
  GLfloat* mapped;
  GLfloat strip[] = {20, 150, 20, 190, 60, 150, 60, 190, 100, 150, 100, 190};
  GLfloat strip_c[] = {1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 1};
  GLushort strip_i[] = {0, 1, 2, 3, 4, 5};
  GLint v;
  glClear(GL_COLOR_BUFFER_BIT);

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, tri_v);
  glColorPointer(3, GL_FLOAT, 0, tri_c);
  glDrawArrays(GL_TRIANGLES, 0, 6);

  glInterleavedArrays(GL_C4UB_V3F, 0, quad);
  glDrawArrays(GL_QUADS, 0, 4);

  glVertexPointer(2, GL_FLOAT, 0, fan_v);
  glColorPointer(3, GL_FLOAT, 0, fan_c);
  glDrawElements(GL_TRIANGLE_FAN, 8, GL_UNSIGNED_BYTE, ub);
  glPushMatrix();
  glTranslatef(-100, 60, 0);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, us);
  glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_INT, ui);
  glTranslatef(-100, 0, 0);
  glMultiDrawArrays(GL_LINE_LOOP, firsts, counts, 2);
  glPopMatrix();

  /* glArrayElement between glBegin and glEnd. */
  glVertexPointer(2, GL_FLOAT, 0, tri_v);
  glColorPointer(3, GL_FLOAT, 0, tri_c);
  glPushMatrix();
  glTranslatef(0, 100, 0);
  glBegin(GL_TRIANGLES);
  glArrayElement(3);
  glArrayElement(4);
  glArrayElement(5);
  glEnd();
  glPopMatrix();

  /* Buffer objects: positions and colours in one, indices in another. */
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof strip + sizeof strip_c, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof strip, strip);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof strip, sizeof strip_c, strip_c);
  glVertexPointer(2, GL_FLOAT, 0, (const GLvoid*)0);
  glColorPointer(3, GL_FLOAT, 0, (const GLvoid*)sizeof strip);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof strip_i, strip_i, GL_STATIC_DRAW);
  glDrawElements(GL_TRIANGLE_STRIP, 6, GL_UNSIGNED_SHORT, (const GLvoid*)0);
  mapped = (GLfloat*)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
  printf("mapped: %d\n", mapped != NULL);
  if (mapped) {
    int i;
    for (i = 0; i < 6; ++i) mapped[2 * i] += 130;
  }
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
  print_errors("draw while mapped");
  printf("unmap: %d\n", glUnmapBuffer(GL_ARRAY_BUFFER));
  glDrawElements(GL_TRIANGLE_STRIP, 6, GL_UNSIGNED_SHORT, (const GLvoid*)0);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
  printf("buffer size: %d\n", v);
  glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
  printf("element binding is the second: %d\n", (GLuint)v == buffers[1]);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

  /* A list keeps the values the arrays had when it was compiled. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPushMatrix();
  glTranslatef(130, 0, 0);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
  glPopMatrix();
  glEndList();
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, buffers);
  glCallList(list);
  print_errors("buffers and lists");

  /* Errors. */
  glVertexPointer(1, GL_FLOAT, 0, tri_v);
  glVertexPointer(2, GL_UNSIGNED_BYTE, 0, tri_v);
  glColorPointer(2, GL_FLOAT, 0, tri_c);
  glVertexPointer(2, GL_FLOAT, -4, tri_v);
  print_errors("bad pointers");
  glVertexPointer(2, GL_FLOAT, 0, tri_v);
  glDrawArrays(GL_TRIANGLES, 0, -1);
  glDrawArrays(0x77, 0, 3);
  glDrawElements(GL_TRIANGLES, 3, GL_INT, ui);
  glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_INT, ui);
  glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW);
  glEnableClientState(0x1234);
  print_errors("bad draws");
  glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
  printf("vertex array size: %d, enabled: %d\n", v, glIsEnabled(GL_VERTEX_ARRAY));
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 3); /* no vertex array: nothing */
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {400, 300, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
