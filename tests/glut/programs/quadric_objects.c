/* GLU's quadrics in GLUT: a lit smooth sphere, a flat-shaded cylinder, a line-style disk and a
 * silhouette partial disk, each in its own place. */
#include <GL/freeglut.h>

static GLUquadric* q;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glEnable(GL_LIGHTING);
  glShadeModel(GL_SMOOTH);
  glTranslatef(-1.0f, -1.0f, 0.0f);
  gluQuadricDrawStyle(q, GLU_FILL);
  gluQuadricNormals(q, GLU_SMOOTH);
  gluSphere(q, 0.75, 15, 10);
  glShadeModel(GL_FLAT);
  glTranslatef(0.0f, 2.0f, 0.0f);
  glPushMatrix();
  glRotatef(300.0f, 1.0f, 0.0f, 0.0f);
  gluQuadricNormals(q, GLU_FLAT);
  gluCylinder(q, 0.5, 0.3, 1.0, 15, 5);
  glPopMatrix();
  glDisable(GL_LIGHTING);
  glColor3f(0.0f, 1.0f, 1.0f);
  glTranslatef(2.0f, -2.0f, 0.0f);
  gluQuadricDrawStyle(q, GLU_LINE);
  gluDisk(q, 0.25, 1.0, 20, 4);
  glColor3f(1.0f, 1.0f, 0.0f);
  glTranslatef(0.0f, 2.0f, 0.0f);
  gluQuadricDrawStyle(q, GLU_SILHOUETTE);
  gluPartialDisk(q, 0.0, 1.0, 20, 4, 0.0, 225.0);
  glPopMatrix();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= h)
    glOrtho(-2.5, 2.5, -2.5 * (GLfloat)h / (GLfloat)w, 2.5 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
  else
    glOrtho(-2.5 * (GLfloat)w / (GLfloat)h, 2.5 * (GLfloat)w / (GLfloat)h, -2.5, 2.5, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  static const GLfloat ambient[] = {0.5f, 0.5f, 0.5f, 1.0f};
  static const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  static const GLfloat model_ambient[] = {0.5f, 0.5f, 0.5f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 300);
  glutCreateWindow("quadrics");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  q = gluNewQuadric();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
