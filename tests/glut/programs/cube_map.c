/* Cube map textures (GL 1.3): six faces of 16 x 16 texels, each a colour with a grid on it,
 * and a sphere and a torus reflecting them (GL_REFLECTION_MAP texture generation); key n
 * uses GL_NORMAL_MAP instead. */
#include <GL/freeglut.h>

enum { kSize = 16 };
static GLubyte faces[6][kSize][kSize][4];
static GLint mode = GL_REFLECTION_MAP;

static void make_faces(void) {
  static const GLubyte colors[6][3] = {{255, 60, 60}, {60, 255, 60}, {60, 60, 255},
                                       {255, 255, 60}, {60, 255, 255}, {255, 60, 255}};
  for (int f = 0; f < 6; ++f)
    for (int i = 0; i < kSize; ++i)
      for (int j = 0; j < kSize; ++j) {
        const int line = (i % 4 == 0) || (j % 4 == 0);
        for (int k = 0; k < 3; ++k) faces[f][i][j][k] = line ? (GLubyte)(colors[f][k] / 3) : colors[f][k];
        faces[f][i][j][3] = 255;
      }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
  glPushMatrix();
  glTranslatef(-1.1f, 0.0f, 0.0f);
  glutSolidSphere(0.9, 32, 24);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.1f, 0.0f, 0.0f);
  glRotatef(60.0f, 1.0f, 0.3f, 0.0f);
  glutSolidTorus(0.3, 0.65, 20, 32);
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'n') {
    mode = GL_NORMAL_MAP;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 200);
  glutCreateWindow("cube map");
  make_faces();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 6; ++f)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, kSize, kSize, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, faces[f]);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
