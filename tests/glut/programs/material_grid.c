/* Materials: twelve spheres in three rows and four columns, as the red book's material.c
 * draws them — no ambient, grey ambient, coloured ambient by row; diffuse only, diffuse with
 * low and with high shininess specular, and emission, by column — lit by one directional
 * light with a global ambient. */
#include <GL/freeglut.h>

static void sphere_at(GLfloat x, GLfloat y, const GLfloat* ambient, const GLfloat* specular,
                      GLfloat shininess, const GLfloat* emission) {
  static const GLfloat diffuse[] = {0.1f, 0.5f, 0.8f, 1.0f};
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, shininess);
  glMaterialfv(GL_FRONT, GL_EMISSION, emission);
  glutSolidSphere(1.0, 24, 16);
  glPopMatrix();
}

static void display(void) {
  static const GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat grey[] = {0.7f, 0.7f, 0.7f, 1.0f};
  static const GLfloat coloured[] = {0.8f, 0.8f, 0.2f, 1.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat glow[] = {0.3f, 0.2f, 0.2f, 0.0f};
  const GLfloat* ambients[3] = {none, grey, coloured};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int row = 0; row < 3; ++row) {
    const GLfloat y = 3.0f - 3.0f * (GLfloat)row;
    sphere_at(-3.75f, y, ambients[row], none, 0.0f, none);
    sphere_at(-1.25f, y, ambients[row], white, 5.0f, none);
    sphere_at(1.25f, y, ambients[row], white, 100.0f, none);
    sphere_at(3.75f, y, ambients[row], none, 0.0f, glow);
  }
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= (h * 2))
    glOrtho(-6.0, 6.0, -3.0 * ((GLfloat)h * 2) / (GLfloat)w, 3.0 * ((GLfloat)h * 2) / (GLfloat)w,
            -10.0, 10.0);
  else
    glOrtho(-6.0 * (GLfloat)w / ((GLfloat)h * 2), 6.0 * (GLfloat)w / ((GLfloat)h * 2), -3.0, 3.0,
            -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  static const GLfloat ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat position[] = {0.0f, 3.0f, 2.0f, 0.0f};
  static const GLfloat model_ambient[] = {0.4f, 0.4f, 0.4f, 1.0f};
  static const GLfloat local_view[] = {0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 300);
  glutCreateWindow("materials");
  glClearColor(0.0f, 0.1f, 0.1f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
  glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
