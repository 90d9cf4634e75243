/* Drawing into the front buffer of a double-buffered window: the scene — depth-tested
 * triangles — drawn into the back buffer and swapped in by the display callback; a rubber band
 * drawn with GL_XOR into GL_FRONT while the left button drags (each glFlush shows it), erased
 * and the scene shown again at the release; key f draws a marker, depth-tested against the
 * scene, into GL_FRONT_AND_BACK (each fragment tested once, written to both); key r reads a
 * pixel of it back from GL_FRONT and from GL_BACK and prints them. At the start both buffers
 * are cleared at once (glDrawBuffer(GL_FRONT_AND_BACK)).
 *
 * With the argument "single", the same drawing in a single-buffered window, where every
 * buffer named is the one front buffer, and no back buffer is read: the pictures a
 * double-buffered window's front buffer shows must be these. (The tests compare them so, and
 * the single-buffered ones with freeglut's: Mesa's GLX windows under Xvfb keep a front buffer
 * of their own that glXSwapBuffers leaves as it was, so freeglut's GL_FRONT after a swap is
 * not the picture swapped in, as GL has it.) */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

static int anchor_x, anchor_y, last_x, last_y, dragging = 0;
static const int h = 200;
static int single = 0;
static GLenum front = GL_FRONT, back = GL_BACK, both = GL_FRONT_AND_BACK;

static void scene(void) {
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.3f, 0.2f);
  glVertex3f(20.0f, 20.0f, -0.2f);
  glVertex3f(220.0f, 40.0f, 0.6f);
  glVertex3f(90.0f, 180.0f, 0.1f);
  glColor3f(0.2f, 0.5f, 0.9f);
  glVertex3f(60.0f, 150.0f, -0.5f);
  glVertex3f(240.0f, 170.0f, 0.5f);
  glVertex3f(200.0f, 10.0f, -0.1f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
}

static void display(void) {
  glDrawBuffer(back);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  scene();
  if (single)
    glFlush();
  else
    glutSwapBuffers();
}

static void band(void) {
  glDrawBuffer(front);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(anchor_x + 0.5f, h - anchor_y - 0.5f);
  glVertex2f(last_x + 0.5f, h - anchor_y - 0.5f);
  glVertex2f(last_x + 0.5f, h - last_y - 0.5f);
  glVertex2f(anchor_x + 0.5f, h - last_y - 0.5f);
  glEnd();
  glDisable(GL_COLOR_LOGIC_OP);
  glFlush();
  glDrawBuffer(back);
}

static void mouse(int button, int state, int x, int y) {
  if (button != GLUT_LEFT_BUTTON) return;
  if (state == GLUT_DOWN) {
    anchor_x = last_x = x;
    anchor_y = last_y = y;
    dragging = 1;
  } else if (dragging) {
    dragging = 0;
    glutPostRedisplay();
  }
}

static void motion(int x, int y) {
  if (!dragging) return;
  if (last_x != anchor_x || last_y != anchor_y) band(); /* erase the last one */
  last_x = x;
  last_y = y;
  band();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'f') {
    glDrawBuffer(both);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glVertex3f(100.0f, 60.0f, 0.0f);
    glVertex3f(180.0f, 60.0f, 0.0f);
    glVertex3f(180.0f, 140.0f, 0.0f);
    glVertex3f(100.0f, 140.0f, 0.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glFlush();
    glDrawBuffer(back);
  }
  if (key == 'r') {
    GLubyte p[4];
    glReadBuffer(GL_FRONT);
    glReadPixels(150, 125, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("front %d %d %d\n", p[0], p[1], p[2]);
    if (!single) {
      glReadBuffer(GL_BACK);
      glReadPixels(150, 125, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
      printf("back %d %d %d\n", p[0], p[1], p[2]);
    }
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  single = argc > 1 && strcmp(argv[1], "single") == 0;
  if (single) back = both = GL_FRONT;
  glutInitDisplayMode((single ? GLUT_SINGLE : GLUT_DOUBLE) | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(260, h);
  glutCreateWindow("front buffer");
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 260.0, 0.0, (GLdouble)h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glDrawBuffer(both);
  glClearColor(0.1f, 0.1f, 0.15f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawBuffer(back);
  glutDisplayFunc(display);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
