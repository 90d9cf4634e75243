/* Scene antialiasing with the accumulation buffer: the scene (a lit torus, cube, sphere and
 * cone) drawn eight times, each with the projection moved by a fraction of a pixel (the
 * jitter table of eight points in the pixel), each pass added with glAccum(GL_ACCUM, 1/8),
 * the sum returned to the colour buffer with glAccum(GL_RETURN, 1.0). Key a switches the
 * jitter off (one pass, no antialiasing). */
#include <GL/freeglut.h>

static const GLfloat jitter8[8][2] = {
    {0.5625f, 0.4375f}, {0.0625f, 0.9375f}, {0.3125f, 0.6875f}, {0.6875f, 0.8125f},
    {0.8125f, 0.1875f}, {0.9375f, 0.5625f}, {0.4375f, 0.0625f}, {0.1875f, 0.3125f}};
static int jittered = 1;

static void scene(void) {
  static const GLfloat torus_diffuse[] = {0.7f, 0.7f, 0.0f, 1.0f};
  static const GLfloat cube_diffuse[] = {0.0f, 0.7f, 0.7f, 1.0f};
  static const GLfloat sphere_diffuse[] = {0.7f, 0.0f, 0.7f, 1.0f};
  static const GLfloat cone_diffuse[] = {0.9f, 0.4f, 0.1f, 1.0f};
  glPushMatrix();
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glTranslatef(-0.80f, 0.35f, 0.0f);
  glRotatef(100.0f, 1.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, torus_diffuse);
  glutSolidTorus(0.275, 0.85, 16, 16);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-0.75f, -0.50f, 0.0f);
  glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
  glRotatef(45.0f, 1.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, cube_diffuse);
  glutSolidCube(1.5);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.75f, 0.60f, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, sphere_diffuse);
  glutSolidSphere(1.0, 16, 16);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.70f, -0.90f, 0.25f);
  glRotatef(-80.0f, 1.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, cone_diffuse);
  glutSolidCone(0.8, 1.6, 20, 4);
  glPopMatrix();
  glPopMatrix();
}

static void display(void) {
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  const int passes = jittered ? 8 : 1;
  glClear(GL_ACCUM_BUFFER_BIT);
  for (int j = 0; j < passes; ++j) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    /* The jitter, a fraction of a pixel: the world window is 4.5 units wide. */
    if (jittered)
      glTranslatef(jitter8[j][0] * 4.5f / (GLfloat)viewport[2],
                   jitter8[j][1] * 4.5f / (GLfloat)viewport[3], 0.0f);
    scene();
    glPopMatrix();
    glAccum(GL_ACCUM, 1.0f / (GLfloat)passes);
  }
  glAccum(GL_RETURN, 1.0f);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= h)
    glOrtho(-2.25, 2.25, -2.25 * h / w, 2.25 * h / w, -10.0, 10.0);
  else
    glOrtho(-2.25 * w / h, 2.25 * w / h, -2.25, 2.25, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'a') {
    jittered = !jittered;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  static const GLfloat ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat position[] = {0.0f, 3.0f, 3.0f, 0.0f};
  static const GLfloat model_ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
  static const GLfloat shininess[] = {50.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
  glutInitWindowSize(250, 250);
  glutCreateWindow("accumulation antialiasing");
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
