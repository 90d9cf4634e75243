/* The rotating square (000, "Double Buffering" and "Idle Callback"): a square turned a step by
 * the idle callback, which changes the angle (t += dt) and posts a redisplay; the display
 * callback clears, draws the square for that angle and swaps the buffers of the double-buffered
 * window, so no partly drawn frame is seen. The text turns the square in a vertex shader given
 * the angle as a uniform; before shaders (its "Pre-OpenGL 3.0" programs) the display callback
 * computes the four corners itself, (cos t, sin t), (−sin t, cos t), (−cos t, −sin t) and
 * (sin t, −cos t), as here. The left button starts the rotation (glutIdleFunc(spin)), the
 * middle one stops it (glutIdleFunc(NULL)); the right button ends the program. The angle moves
 * by steps, not by time, so every run draws the same frames. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

#define DEGREES_TO_RADIANS (3.14159265358979 / 180.0)

static GLfloat t = 0.0;        /* the angle, in degrees */
static const GLfloat dt = 5.0; /* its step a frame */

void mydisplay(void) {
  const GLfloat theta = t * DEGREES_TO_RADIANS;
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_POLYGON);
  glColor3f(1.0, 0.0, 0.0);
  glVertex2f(cos(theta), sin(theta));
  glColor3f(0.0, 1.0, 0.0);
  glVertex2f(-sin(theta), cos(theta));
  glColor3f(0.0, 0.0, 1.0);
  glVertex2f(-cos(theta), -sin(theta));
  glColor3f(1.0, 1.0, 1.0);
  glVertex2f(sin(theta), -cos(theta));
  glEnd();
  glutSwapBuffers();
}

void myidle(void) {
  t += dt;
  if (t >= 360.0) t -= 360.0;
  glutPostRedisplay();
}

void mymouse(int btn, int state, int x, int y) {
  (void)x;
  (void)y;
  if (btn == GLUT_LEFT_BUTTON && state == GLUT_DOWN) glutIdleFunc(myidle);
  if (btn == GLUT_MIDDLE_BUTTON && state == GLUT_DOWN) glutIdleFunc(NULL);
  if (btn == GLUT_RIGHT_BUTTON && state == GLUT_DOWN) exit(0);
}

void init(void) {
  glClearColor(0.0, 0.0, 0.0, 1.0);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-1.5, 1.5, -1.5, 1.5);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(400, 400);
  glutInitWindowPosition(0, 0);
  glutCreateWindow("rotating square");
  glutDisplayFunc(mydisplay);
  glutIdleFunc(myidle);
  glutMouseFunc(mymouse);
  init();
  glutMainLoop();
  return 0;
}
