/* Texture coordinate generation: a one-dimensional stripe texture on a lit teapot, s made by
 * GL_OBJECT_LINEAR from the plane x = 0 (stripes fixed to the object); e switches to
 * GL_EYE_LINEAR (stripes fixed to the eye). */
#include <GL/freeglut.h>

enum { kWidth = 32 };
static GLubyte stripes[3 * kWidth];
static GLenum mode = GL_OBJECT_LINEAR;

static void display(void) {
  static const GLfloat plane[] = {1.5f, 0.0f, 0.0f, 0.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)mode);
  glTexGenfv(GL_S, mode == GL_OBJECT_LINEAR ? GL_OBJECT_PLANE : GL_EYE_PLANE, plane);
  glPushMatrix();
  glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
  glutSolidTeapot(2.0);
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= h)
    glOrtho(-3.5, 3.5, -3.5 * (GLfloat)h / (GLfloat)w, 3.5 * (GLfloat)h / (GLfloat)w, -3.5, 3.5);
  else
    glOrtho(-3.5 * (GLfloat)w / (GLfloat)h, 3.5 * (GLfloat)w / (GLfloat)h, -3.5, 3.5, -3.5, 3.5);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'e') {
    mode = mode == GL_OBJECT_LINEAR ? GL_EYE_LINEAR : GL_OBJECT_LINEAR;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 300);
  glutCreateWindow("texgen");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  for (int j = 0; j < kWidth; ++j) {
    stripes[3 * j] = (GLubyte)((j <= 4) ? 255 : 0);
    stripes[3 * j + 1] = (GLubyte)((j > 4) ? 255 : 0);
    stripes[3 * j + 2] = 0;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, kWidth, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_1D);
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CW);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
