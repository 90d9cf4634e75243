/* Texture objects and sub-images: two textures bound in turn (glBindTexture) on two squares,
 * one a checkerboard with nearest filtering, one a gradient with linear filtering and clamped
 * wrapping; key s replaces a 16 x 16 block of the checkerboard with glTexSubImage2D, key c
 * copies a part of the frame buffer into the gradient (glCopyTexSubImage2D). (The window is
 * 160 pixels high so that no pixel centre falls on a texel boundary, where NEAREST may pick
 * either texel.) */
#include <GL/freeglut.h>

static GLubyte checker[64][64][4];
static GLubyte gradient[32][32][4];
static GLubyte block[16][16][4];
static GLuint names[2];

static void make_images(void) {
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const GLubyte c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) ? 255 : 0;
      checker[i][j][0] = c;
      checker[i][j][1] = c;
      checker[i][j][2] = c;
      checker[i][j][3] = 255;
    }
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      gradient[i][j][0] = (GLubyte)(i * 8);
      gradient[i][j][1] = (GLubyte)(j * 8);
      gradient[i][j][2] = 128;
      gradient[i][j][3] = 255;
    }
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      block[i][j][0] = (GLubyte)(((i & 0x4) == 0) ^ ((j & 0x4) == 0) ? 255 : 0);
      block[i][j][1] = 0;
      block[i][j][2] = 0;
      block[i][j][3] = 255;
    }
}

static void square(GLfloat x) {
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(x, -0.8f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex2f(x + 0.85f, -0.8f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex2f(x + 0.85f, 0.8f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex2f(x, 0.8f);
  glEnd();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  square(-0.9f);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  square(0.05f);
  glDisable(GL_TEXTURE_2D);
  glFlush();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 's') {
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 12, 44, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glutPostRedisplay();
  }
  if (key == 'c') {
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 40, 60, 20, 20);
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(300, 160);
  glutCreateWindow("texture objects");
  glClearColor(0.0f, 0.0f, 0.3f, 0.0f);
  make_images();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, gradient);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
