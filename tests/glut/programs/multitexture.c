/* Multitexturing (GL 1.3): two texture units on one quadrilateral — unit 0 a checkerboard
 * with GL_REPLACE, unit 1 a gradient of stripes modulating it — each with its own texture
 * coordinates (glMultiTexCoord2f), the second unit's turned by the texture matrix; key m
 * switches unit 1 off. */
#include <GL/freeglut.h>

static GLubyte checker[32][32][3];
static GLubyte stripes[16][16][3];
static GLuint names[2];
static int second_unit = 1;

static void make_images(void) {
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      const GLubyte c = ((i & 4) ^ (j & 4)) ? 255 : 40;
      checker[i][j][0] = c;
      checker[i][j][1] = c;
      checker[i][j][2] = (GLubyte)(c / 2 + 60);
    }
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      stripes[i][j][0] = (GLubyte)(j * 16);
      stripes[i][j][1] = (GLubyte)((i & 2) ? 255 : 90);
      stripes[i][j][2] = 255;
    }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glActiveTexture(GL_TEXTURE1);
  if (second_unit)
    glEnable(GL_TEXTURE_2D);
  else
    glDisable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
  glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f);
  glVertex2f(-0.8f, -0.8f);
  glMultiTexCoord2f(GL_TEXTURE0, 2.0f, 0.0f);
  glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 0.0f);
  glVertex2f(0.8f, -0.8f);
  glMultiTexCoord2f(GL_TEXTURE0, 2.0f, 2.0f);
  glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 1.0f);
  glVertex2f(0.8f, 0.8f);
  glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 2.0f);
  glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 1.0f);
  glVertex2f(-0.8f, 0.8f);
  glEnd();
  glFlush();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'm') {
    second_unit = !second_unit;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("multitexture");
  make_images();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(2, names);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.0f);
  glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
  glTranslatef(-0.5f, -0.5f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
