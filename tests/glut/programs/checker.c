/* Texture mapping: a 64 x 64 checkerboard made in the program, in a texture object, on two
 * quadrilaterals — one facing the eye, one turned away in perspective — with nearest filtering
 * and repeat wrapping. */
#include <GL/freeglut.h>

enum { kSize = 64 };
static GLubyte image[kSize][kSize][4];
static GLuint name;

static void make_checkerboard(void) {
  for (int i = 0; i < kSize; ++i)
    for (int j = 0; j < kSize; ++j) {
      const GLubyte c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) ? 255 : 0;
      image[i][j][0] = c;
      image[i][j][1] = c;
      image[i][j][2] = c;
      image[i][j][3] = 255;
    }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glBindTexture(GL_TEXTURE_2D, name);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.0f, -1.0f, 0.0f);
  glTexCoord2f(0.0f, 1.0f); glVertex3f(-2.0f, 1.0f, 0.0f);
  glTexCoord2f(1.0f, 1.0f); glVertex3f(0.0f, 1.0f, 0.0f);
  glTexCoord2f(1.0f, 0.0f); glVertex3f(0.0f, -1.0f, 0.0f);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(1.0f, -1.0f, 0.0f);
  glTexCoord2f(0.0f, 2.0f); glVertex3f(1.0f, 1.0f, 0.0f);
  glTexCoord2f(2.0f, 2.0f); glVertex3f(2.41421f, 1.0f, -1.41421f);
  glTexCoord2f(2.0f, 0.0f); glVertex3f(2.41421f, -1.0f, -1.41421f);
  glEnd();
  glFlush();
  glDisable(GL_TEXTURE_2D);
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.6f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 320);
  glutCreateWindow("checker");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  make_checkerboard();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
