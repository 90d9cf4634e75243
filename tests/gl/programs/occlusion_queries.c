/* Occlusion queries (GL 1.5 §4.1.6A): the samples that pass the depth test of what a query
 * brackets — a square in front of an occluder, behind it, half behind, with the depth test off,
 * under the alpha and stencil tests, lines and points, and queries compiled into a display list;
 * the query objects' names and states, and the errors of calls out of order. */
#define GL_GLEXT_PROTOTYPES /* gl.h then declares GL 1.5's queries */
#include "window.h"

static GLuint ids[8];

static void square(float x, float y, float size, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x, y, z);
  glVertex3f(x + size, y, z);
  glVertex3f(x + size, y + size, z);
  glVertex3f(x, y + size, z);
  glEnd();
}

/* The result (which waits for it), after which it is available. (Before, Mesa's may not be
 * yet; Facet's always is.) */
static GLuint result(GLuint id) {
  GLuint r = 12345, available = 0;
  glGetQueryObjectuiv(id, GL_QUERY_RESULT, &r);
  glGetQueryObjectuiv(id, GL_QUERY_RESULT_AVAILABLE, &available);
  if (!available) printf("  (not available)\n");
  return r;
}

void init(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 128, 0, 128, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
}

void display(void) {
  GLint bits = -1, current = -1;
  GLuint list;
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glGenQueries(8, ids);
  printf("is query before begin: %d\n", glIsQuery(ids[0]));
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
  printf("counter bits > 0: %d\n", bits > 0);

  /* The occluder: a 64 × 64 square at depth 0 (window z ½). */
  glColor3f(0.5f, 0.5f, 0.5f);
  square(32, 32, 64, 0);

  glColor3f(0.9f, 0.2f, 0.2f);
  glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current);
  printf("current query is the first: %d\n", current == (GLint)ids[0]);
  square(40, 40, 16, 1); /* in front: all 256 */
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, ids[1]);
  square(60, 60, 16, -1); /* behind: none */
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, ids[2]);
  square(88, 40, 16, -1); /* half behind */
  square(8, 8, 10, 2);    /* and another square in the open */
  glEndQuery(GL_SAMPLES_PASSED);
  printf("in front %u, behind %u, half behind and another %u\n", result(ids[0]), result(ids[1]),
         result(ids[2]));
  printf("is query after end: %d\n", glIsQuery(ids[0]));

  /* No depth test: everything counts; the alpha test and the stencil test filter. */
  glDisable(GL_DEPTH_TEST);
  glBeginQuery(GL_SAMPLES_PASSED, ids[3]);
  square(60, 60, 16, -1);
  glEndQuery(GL_SAMPLES_PASSED);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glBeginQuery(GL_SAMPLES_PASSED, ids[4]);
  glBegin(GL_QUADS);
  glColor4f(0.2f, 0.9f, 0.2f, 0);
  glVertex2f(0, 100);
  glColor4f(0.2f, 0.9f, 0.2f, 1);
  glVertex2f(32, 100);
  glVertex2f(32, 120);
  glColor4f(0.2f, 0.9f, 0.2f, 0);
  glVertex2f(0, 120);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_ALPHA_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 0, 0xFF);
  glBeginQuery(GL_SAMPLES_PASSED, ids[5]);
  square(100, 100, 16, 0);
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_STENCIL_TEST);
  printf("no depth test %u, alpha test %u, stencil never %u\n", result(ids[3]), result(ids[4]),
         result(ids[5]));

  /* Lines and points; a query in a display list. */
  glColor3f(0.3f, 0.6f, 1);
  glBeginQuery(GL_SAMPLES_PASSED, ids[6]);
  glBegin(GL_LINES);
  glVertex2f(4.5f, 70.5f);
  glVertex2f(28.5f, 70.5f);
  glEnd();
  glPointSize(3);
  glBegin(GL_POINTS);
  glVertex2f(10.5f, 80.5f);
  glVertex2f(20.5f, 80.5f);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  printf("a line and two points %u\n", result(ids[6]));
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBeginQuery(GL_SAMPLES_PASSED, ids[7]);
  square(100, 8, 12, 0);
  glEndQuery(GL_SAMPLES_PASSED);
  glEndList();
  printf("compiled, not run: is query %d\n", glIsQuery(ids[7]));
  glCallList(list);
  printf("the list's query %u\n", result(ids[7]));

  /* Errors. */
  print_errors("none so far");
  glEndQuery(GL_SAMPLES_PASSED);
  print_errors("end without begin");
  glBeginQuery(GL_SAMPLES_PASSED, 0);
  print_errors("begin query 0");
  glBeginQuery(GL_TEXTURE_2D, ids[0]);
  print_errors("begin a bad target");
  glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
  glBeginQuery(GL_SAMPLES_PASSED, ids[1]);
  print_errors("begin while active");
  glGetQueryObjectuiv(ids[0], GL_QUERY_RESULT, &list);
  print_errors("result of the active query");
  glBegin(GL_POINTS);
  glEndQuery(GL_SAMPLES_PASSED);
  glEnd();
  print_errors("end between begin and end");
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &current);
  print_errors("a bad pname");
  glGetQueryObjectiv(ids[0], GL_CURRENT_QUERY, &current);
  print_errors("a bad object pname");
  glGetQueryObjectiv(9999, GL_QUERY_RESULT, &current);
  print_errors("no such query");
  glGenQueries(-1, ids);
  print_errors("negative count");
  glDeleteQueries(8, ids);
  for (i = 0; i < 8; ++i)
    if (glIsQuery(ids[i])) printf("query %d survived deletion\n", i);
  print_errors("after deleting");
}

int main(int argc, char** argv) {
  struct window w = {128, 128, 24, 8, 0};
  return run_window(argc, argv, w, init, display);
}
