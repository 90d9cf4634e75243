/* The accumulation buffer (GL 1.5 §4.2.4), as the red book's accanti.c and the texts' motion
 * blur use it: a scene drawn eight times with sub-pixel jitter and averaged by GL_ACCUM, then
 * GL_RETURN; a trail of squares decayed by GL_MULT; GL_LOAD, GL_ADD and GL_RETURN's scale inside
 * a scissor rectangle; the state and the errors. */
#include "window.h"

#define W 192
#define H 128

/* The red book's jitter8 (jitter.h). */
static const float jitter[8][2] = {{-0.334818f, 0.435331f}, {0.286438f, -0.393495f},
                                   {0.459462f, 0.141540f},  {-0.414498f, -0.192829f},
                                   {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f},
                                   {0.102254f, 0.299133f},  {0.164216f, -0.054399f}};

static void scene(void) {
  glColor3f(1, 0.8f, 0.2f);
  glBegin(GL_TRIANGLES);
  glVertex2f(10, 10);
  glVertex2f(80, 30);
  glVertex2f(30, 110);
  glEnd();
  glColor3f(0.2f, 0.6f, 1);
  glBegin(GL_LINES);
  glVertex2f(5, 60);
  glVertex2f(90, 120);
  glEnd();
}

void init(void) {
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  glClearAccum(0, 0, 0, 0);
}

void display(void) {
  GLfloat v[4];
  GLint bits;
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);

  /* Antialiasing by jitter: eight passes, each a sub-pixel shift of the projection. */
  for (i = 0; i < 8; ++i) {
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslatef(jitter[i][0] * 2.0f / W, jitter[i][1] * 2.0f / H, 0);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    scene();
    glAccum(GL_ACCUM, 1.0f / 8);
  }
  glAccum(GL_RETURN, 1.0f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);

  /* Motion blur, right half: the trail fades by half at each step. */
  glEnable(GL_SCISSOR_TEST);
  glScissor(96, 0, 96, H);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (i = 0; i < 6; ++i) {
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.9f, 0.3f, 0.5f);
    glRectf(100.0f + 12 * i, 20, 115.0f + 12 * i, 50);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_ACCUM, 0.5f);
  }
  glAccum(GL_RETURN, 1.8f);

  /* GL_LOAD, GL_ADD, then GL_RETURN with a scale, in the top right. */
  glScissor(110, 70, 70, 50);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.2f, 0.4f, 0.6f);
  glRectf(110, 70, 180, 120);
  glAccum(GL_LOAD, 0.5f);
  glAccum(GL_ADD, 0.1f);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, 1.5f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_SCISSOR_TEST);

  glClearAccum(0.25f, -2, 0.5f, 1);
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
  printf("accum clear %.2f %.2f %.2f %.2f\n", v[0], v[1], v[2], v[3]);
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  printf("accum red bits %d\n", bits);
  glAccum(GL_RGB, 1);
  print_errors("bad op");
}

int main(int argc, char** argv) {
  struct window w = {W, H, 0, 0, 16};
  return run_window(argc, argv, w, init, display);
}
