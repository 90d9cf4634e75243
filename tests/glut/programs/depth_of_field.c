/* Depth of field with the accumulation buffer: five teapots at different depths, drawn eight
 * times through frusta jittered about the plane in focus (z = -5, the middle teapot), the
 * eye moved by up to a tenth of a unit and the window by a fraction of a pixel, as the red
 * book's accPerspective does; the passes averaged with GL_ACCUM and returned. */
#include <GL/freeglut.h>
#include <math.h>

static const GLfloat jitter8[8][2] = {
    {-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f},
    {-0.414498f, -0.192829f}, {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f},
    {0.102254f, 0.299133f},  {0.164216f, -0.054399f}};

/* gluPerspective's frustum moved by (pixdx, pixdy) pixels and the eye by (eyedx, eyedy),
 * keeping the plane at `focus` still. */
static void accFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                       GLdouble zNear, GLdouble zFar, GLdouble pixdx, GLdouble pixdy,
                       GLdouble eyedx, GLdouble eyedy, GLdouble focus) {
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  const GLdouble xwsize = right - left, ywsize = top - bottom;
  const GLdouble dx = -(pixdx * xwsize / (GLdouble)viewport[2] + eyedx * zNear / focus);
  const GLdouble dy = -(pixdy * ywsize / (GLdouble)viewport[3] + eyedy * zNear / focus);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(left + dx, right + dx, bottom + dy, top + dy, zNear, zFar);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef((GLfloat)-eyedx, (GLfloat)-eyedy, 0.0f);
}

static void accPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar,
                           GLdouble pixdx, GLdouble pixdy, GLdouble eyedx, GLdouble eyedy,
                           GLdouble focus) {
  const GLdouble fov2 = ((fovy * 3.14159265358979323846) / 180.0) / 2.0;
  const GLdouble top = zNear / (cos(fov2) / sin(fov2));
  const GLdouble right = top * aspect;
  accFrustum(-right, right, -top, top, zNear, zFar, pixdx, pixdy, eyedx, eyedy, focus);
}

static void teapot(GLfloat x, GLfloat y, GLfloat z, GLfloat r, GLfloat g, GLfloat b) {
  const GLfloat diffuse[] = {r, g, b, 1.0f};
  const GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
  glPushMatrix();
  glTranslatef(x, y, z);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glutSolidTeapot(0.5);
  glPopMatrix();
}

static void display(void) {
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (int j = 0; j < 8; ++j) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    accPerspective(45.0, (GLdouble)viewport[2] / (GLdouble)viewport[3], 1.0, 15.0, 0.0, 0.0,
                   0.33 * jitter8[j][0], 0.33 * jitter8[j][1], 5.0);
    teapot(-1.1f, -0.5f, -4.5f, 0.1f, 0.2f, 0.8f);
    teapot(-0.5f, -0.5f, -5.0f, 0.8f, 0.7f, 0.1f);
    teapot(0.2f, -0.5f, -5.5f, 0.7f, 0.1f, 0.3f);
    teapot(1.0f, -0.5f, -6.0f, 0.1f, 0.7f, 0.3f);
    teapot(1.8f, -0.5f, -7.0f, 0.8f, 0.8f, 0.8f);
    glAccum(GL_ACCUM, 0.125f);
  }
  glAccum(GL_RETURN, 1.0f);
  glFlush();
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {0.0f, 3.0f, 3.0f, 0.0f};
  static const GLfloat ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
  glutInitWindowSize(320, 200);
  glutCreateWindow("depth of field");
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glFrontFace(GL_CW);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
