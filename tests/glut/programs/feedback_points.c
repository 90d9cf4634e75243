/* Feedback: a line strip and a point drawn in GL_FEEDBACK mode (GL_3D_COLOR), the buffer's
 * tokens and values printed, then drawn for real. */
#include <GL/freeglut.h>
#include <stdio.h>

static void draw(void) {
  glBegin(GL_LINE_STRIP);
  for (GLint i = 0; i < 8; ++i) glVertex2f((GLfloat)i, 10.0f * (GLfloat)(i % 3));
  glEnd();
  glPassThrough(7.0f);
  glBegin(GL_POINTS);
  glVertex2f(-100.0f, -100.0f); /* outside: no token */
  glVertex2f(3.0f, 5.0f);
  glEnd();
}

static void display(void) {
  static GLfloat buffer[1024];
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 8.0, 0.0, 25.0, -1.0, 1.0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.5f, 0.25f);
  glFeedbackBuffer(1024, GL_3D_COLOR, buffer);
  glRenderMode(GL_FEEDBACK);
  draw();
  const GLint n = glRenderMode(GL_RENDER);
  printf("%d values\n", n);
  for (GLint i = 0; i < n; ++i) printf("%s%.2f", i % 8 == 0 ? "\n" : " ", buffer[i]);
  printf("\n");
  draw();
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(160, 100);
  glutCreateWindow("feedback");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
