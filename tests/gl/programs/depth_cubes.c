/* Three smooth-coloured cubes that cut into each other under a perspective camera
 * (gluPerspective, gluLookAt), placed with glPushMatrix/glRotate/glTranslate/glScale, hidden
 * surfaces removed by the depth buffer (GL_LESS, then GL_LEQUAL for a second pass). */
#include "window.h"

static const GLfloat corners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                      {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
static const GLfloat colors[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                     {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
static const int faces[6][4] = {{0, 3, 2, 1}, {2, 3, 7, 6}, {0, 4, 7, 3},
                                {1, 2, 6, 5}, {4, 5, 6, 7}, {0, 1, 5, 4}};

static void cube(void) {
  int f, k;
  glBegin(GL_QUADS);
  for (f = 0; f < 6; ++f)
    for (k = 0; k < 4; ++k) {
      glColor3fv(colors[faces[f][k]]);
      glVertex3fv(corners[faces[f][k]]);
    }
  glEnd();
}

void init(void) {
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 4.0 / 3.0, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(4.0, 5.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  cube();
  glPopMatrix();

  glPushMatrix();
  glTranslatef(1.2f, 0.5f, 0.3f);
  glRotated(45.0, 1.0, 1.0, 0.0);
  glScalef(0.8f, 0.8f, 0.8f);
  cube();
  glPopMatrix();

  glDepthFunc(GL_LEQUAL);
  glPushMatrix();
  glTranslatef(-1.5f, -0.4f, 1.0f);
  glRotatef(-20.0f, 0.3f, 0.2f, 1.0f);
  glScalef(0.6f, 1.4f, 0.6f);
  cube();
  glPopMatrix();
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {400, 300, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
