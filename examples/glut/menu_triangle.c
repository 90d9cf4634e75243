/* A GLUT menu (001, "Using Menus" and "GLUT subMenus"): a triangle undulating back and forth as
 * the program proceeds (the idle callback moves it a step and posts a redisplay), its colour
 * changed from a menu on the right button, with a sub-menu of colours, as the notes describe
 * (their complete code, Fig. 2.44, is not printed): glutCreateMenu(myMenu) returning the menu's
 * id, glutAddMenuEntry(name, value) handled in myMenu's switch, glutAddSubMenu(name, menuID)
 * with the sub-menu made first, glutAttachMenu(GLUT_RIGHT_BUTTON). Double buffered; the motion
 * is by steps, not time, so every run draws the same frames. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

static int step = 0;                     /* frames so far */
static GLfloat color[3] = {1, 0, 0};     /* the triangle's colour */
static GLfloat speed = 1;                /* steps per frame */

void myMenu(int num) {
  switch (num) {
    case 1:
      color[0] = 1, color[1] = 0, color[2] = 0;
      break;
    case 2:
      color[0] = 0, color[1] = 1, color[2] = 0;
      break;
    case 3:
      color[0] = 0, color[1] = 0, color[2] = 1;
      break;
    case 4:
      speed *= 2;
      break;
    case 5:
      exit(0);
  }
  glutPostRedisplay();
}

void myDisplay(void) {
  const GLfloat x = 0.5f * (GLfloat)sin(step * speed * 0.1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3fv(color);
  glBegin(GL_TRIANGLES);
  glVertex2f(x - 0.3f, -0.3f);
  glVertex2f(x + 0.3f, -0.3f);
  glVertex2f(x, 0.4f);
  glEnd();
  glutSwapBuffers();
}

void myIdle(void) {
  ++step;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  int colours;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 240);
  glutCreateWindow("menus");
  glutDisplayFunc(myDisplay);
  glutIdleFunc(myIdle);
  colours = glutCreateMenu(myMenu);
  glutAddMenuEntry("Red", 1);
  glutAddMenuEntry("Green", 2);
  glutAddMenuEntry("Blue", 3);
  glutCreateMenu(myMenu);
  glutAddSubMenu("Colour", colours);
  glutAddMenuEntry("Faster", 4);
  glutAddMenuEntry("Quit", 5);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  glutMainLoop();
  return 0;
}
