/* A 3D texture (GL 1.2): a 16 x 16 x 16 block of colours (red along s, green along t, blue
 * along r) sampled with linear filtering on three slices through it at different r and
 * angles; key r moves the slices along r. */
#include <GL/freeglut.h>

enum { kN = 16 };
static GLubyte block[kN][kN][kN][3];
static GLfloat offset = 0.0f;

static void make_block(void) {
  for (int r = 0; r < kN; ++r)
    for (int t = 0; t < kN; ++t)
      for (int s = 0; s < kN; ++s) {
        block[r][t][s][0] = (GLubyte)(s * 17);
        block[r][t][s][1] = (GLubyte)(t * 17);
        block[r][t][s][2] = (GLubyte)(((r & 4) == 0) ? r * 17 : 255 - r * 17);
      }
}

static void slice(GLfloat x, GLfloat r0, GLfloat r1) {
  glBegin(GL_QUADS);
  glTexCoord3f(0.0f, 0.0f, r0 + offset);
  glVertex2f(x, -0.6f);
  glTexCoord3f(1.0f, 0.0f, r0 + offset);
  glVertex2f(x + 0.55f, -0.6f);
  glTexCoord3f(1.0f, 1.0f, r1 + offset);
  glVertex2f(x + 0.55f, 0.6f);
  glTexCoord3f(0.0f, 1.0f, r1 + offset);
  glVertex2f(x, 0.6f);
  glEnd();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_3D);
  slice(-0.9f, 0.1f, 0.1f);
  slice(-0.275f, 0.0f, 1.0f);
  slice(0.35f, 0.9f, 0.3f);
  glDisable(GL_TEXTURE_3D);
  glFlush();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'r') {
    offset += 0.15f;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(300, 160);
  glutCreateWindow("3D texture");
  make_block();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, kN, kN, kN, 0, GL_RGB, GL_UNSIGNED_BYTE, block);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
