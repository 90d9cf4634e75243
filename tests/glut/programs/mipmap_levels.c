/* Mipmaps: six levels of a texture, each a solid colour of its own (32 x 32 yellow down to 1 x 1
 * white), on a long quadrilateral running away from the eye, so that the levels GL chooses show
 * as bands, with GL_NEAREST_MIPMAP_NEAREST. */
#include <GL/freeglut.h>

static GLubyte levels[6][32 * 32 * 4];

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.0f, -1.0f, 0.0f);
  glTexCoord2f(0.0f, 8.0f); glVertex3f(-2.0f, 1.0f, 0.0f);
  glTexCoord2f(8.0f, 8.0f); glVertex3f(2000.0f, 1.0f, -6000.0f);
  glTexCoord2f(8.0f, 0.0f); glVertex3f(2000.0f, -1.0f, -6000.0f);
  glEnd();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 30000.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  static const GLubyte colours[6][3] = {{255, 255, 0}, {255, 0, 255}, {255, 0, 0},
                                        {0, 255, 0},   {0, 0, 255},   {255, 255, 255}};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 200);
  glutCreateWindow("mipmaps");
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);
  glTranslatef(0.0f, 0.0f, -3.6f);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint name;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  for (int level = 0, size = 32; level < 6; ++level, size /= 2) {
    for (int i = 0; i < size * size; ++i) {
      levels[level][4 * i] = colours[level][0];
      levels[level][4 * i + 1] = colours[level][1];
      levels[level][4 * i + 2] = colours[level][2];
      levels[level][4 * i + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 levels[level]);
  }
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glEnable(GL_TEXTURE_2D);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
