/* Motion blur with the accumulation buffer: a square moving to the right on idle leaves a
 * fading trail; each frame the accumulated picture is scaled down (glAccum(GL_MULT, 0.7)),
 * the new frame added at 0.3 (GL_ACCUM) and the sum returned to the back buffer. Key s stops
 * the motion. */
#include <GL/freeglut.h>

static float x = -0.8f;
static int moving = 1;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.9f, 0.3f);
  glRectf(x - 0.1f, -0.1f, x + 0.1f, 0.1f);
  glColor3f(0.2f, 0.5f, 1.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(x, 0.2f);
  glVertex2f(x - 0.15f, 0.45f);
  glVertex2f(x + 0.15f, 0.45f);
  glEnd();
  glAccum(GL_MULT, 0.7f);
  glAccum(GL_ACCUM, 0.3f);
  glAccum(GL_RETURN, 1.0f);
  glutSwapBuffers();
}

static void idle(void) {
  if (!moving) return;
  x += 0.07f;
  if (x > 0.9f) x = -0.9f;
  glutPostRedisplay();
}

static void keyboard(unsigned char key, int px, int py) {
  (void)px;
  (void)py;
  if (key == 's') {
    moving = 0;
    glutIdleFunc(NULL);
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_ACCUM);
  glutInitWindowSize(300, 150);
  glutCreateWindow("motion blur");
  glClearColor(0.05f, 0.05f, 0.1f, 0.0f);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-1.0, 1.0, -0.5, 0.5);
  glMatrixMode(GL_MODELVIEW);
  glClear(GL_ACCUM_BUFFER_BIT);
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
