/* Prints every callback GLUT makes, with its arguments and the elapsed time, so that a script of
 * input (FACET_GLUT_EVENTS) can be checked against what the program saw; 'q' ends it. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static void say(const char* what) {
  printf("%5d %s\n", glutGet(GLUT_ELAPSED_TIME), what);
  fflush(stdout);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glutSwapBuffers();
  say("display");
}

static void reshape(int w, int h) {
  char line[64];
  glViewport(0, 0, w, h);
  snprintf(line, sizeof line, "reshape %dx%d", w, h);
  say(line);
}

static void keyboard(unsigned char key, int x, int y) {
  char line[64];
  snprintf(line, sizeof line, "key %d at %d,%d modifiers %d", key, x, y, glutGetModifiers());
  say(line);
  if (key == 'q') exit(0);
}

static void special(int key, int x, int y) {
  char line[64];
  snprintf(line, sizeof line, "special %d at %d,%d", key, x, y);
  say(line);
}

static void mouse(int button, int state, int x, int y) {
  char line[64];
  snprintf(line, sizeof line, "mouse %d %s at %d,%d", button, state == GLUT_DOWN ? "down" : "up",
           x, y);
  say(line);
  glutPostRedisplay();
}

static void motion(int x, int y) {
  char line[64];
  snprintf(line, sizeof line, "motion %d,%d", x, y);
  say(line);
}

static void passive(int x, int y) {
  char line[64];
  snprintf(line, sizeof line, "passive %d,%d", x, y);
  say(line);
}

static void menu(int value) {
  char line[64];
  snprintf(line, sizeof line, "menu %d", value);
  say(line);
}

static void timer(int value) {
  char line[64];
  snprintf(line, sizeof line, "timer %d", value);
  say(line);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(40, 30);
  glutCreateWindow("input");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutSpecialFunc(special);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutPassiveMotionFunc(passive);
  glutTimerFunc(250, timer, 7);
  glutCreateMenu(menu);
  glutAddMenuEntry("five", 5);
  glutAttachMenu(GLUT_MIDDLE_BUTTON);
  glutMainLoop();
  return 0;
}
