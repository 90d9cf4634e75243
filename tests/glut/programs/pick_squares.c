/* Picking: a 3 x 3 grid of squares, each named in the selection buffer by its row and column;
 * a left click renders the grid again in GL_SELECT mode inside a 5 x 5 pick matrix at the
 * pointer, prints the hit records and steps the colour of each square hit. */
#include <GL/freeglut.h>
#include <stdio.h>

static int board[3][3];

static void draw_squares(GLenum mode) {
  for (GLuint i = 0; i < 3; ++i) {
    if (mode == GL_SELECT) glLoadName(i);
    for (GLuint j = 0; j < 3; ++j) {
      if (mode == GL_SELECT) glPushName(j);
      glColor3f((GLfloat)i / 3.0f, (GLfloat)j / 3.0f, (GLfloat)board[i][j] / 3.0f);
      glRecti((GLint)i, (GLint)j, (GLint)i + 1, (GLint)j + 1);
      if (mode == GL_SELECT) glPopName();
    }
  }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  draw_squares(GL_RENDER);
  glFlush();
}

static void mouse(int button, int state, int x, int y) {
  GLuint hits_buffer[512];
  GLint viewport[4];
  if (button != GLUT_LEFT_BUTTON || state != GLUT_DOWN) return;
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(512, hits_buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5.0, 5.0, viewport);
  gluOrtho2D(0.0, 3.0, 0.0, 3.0);
  draw_squares(GL_SELECT);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  const GLint hits = glRenderMode(GL_RENDER);
  printf("%d hits at %d,%d\n", hits, x, y);
  const GLuint* p = hits_buffer;
  for (GLint h = 0; h < hits; ++h) {
    const GLuint names = *p++;
    p += 2; /* the depths */
    printf(" names:");
    GLuint ij[2] = {0, 0};
    for (GLuint n = 0; n < names; ++n) {
      printf(" %u", *p);
      if (n < 2) ij[n] = *p;
      ++p;
    }
    printf("\n");
    board[ij[0]][ij[1]] = (board[ij[0]][ij[1]] + 1) % 3;
  }
  glutPostRedisplay();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 3.0, 0.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(150, 150);
  glutCreateWindow("pick squares");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMouseFunc(mouse);
  glutMainLoop();
  return 0;
}
