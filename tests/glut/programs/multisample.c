/* Multisampling (GLUT_MULTISAMPLE): a pinwheel of lines 1.5 pixels wide and a fan of thin
 * triangles in a window of four samples a pixel, each pixel's colour the average of its
 * samples; key m turns GL_MULTISAMPLE off and on (off, the window is drawn as a single-sampled
 * one would be, every sample of a pixel alike). The program prints the window's samples as GL
 * and GLUT give them, and whether glutGetModeValues offers four.
 *
 * With the argument "reference", the same pictures are made without multisampling: each
 * multisampled frame as four passes, the scene moved each time so that the pixel centres fall
 * where the samples of the pattern lie (Direct3D's standard four: (−1/8, −3/8), (3/8, −1/8),
 * (−3/8, 1/8), (1/8, 3/8) of a pixel from its centre, y up, as llvmpipe places them in a
 * framebuffer object), averaged in the accumulation
 * buffer; each line a rectangle of its width, as a multisampled line covers the samples of its
 * rectangle. (The tests compare Facet's multisampled frames with Mesa's reference ones: Mesa's
 * llvmpipe resolves a multisampled buffer by taking one sample of each pixel.) */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int multisample = 1, reference = 0;
static const GLfloat kPixel = 4.0f / 400.0f; /* world units a pixel */
static const GLfloat kSamples[4][2] = {
    {-0.125f, -0.375f}, {0.375f, -0.125f}, {-0.375f, 0.125f}, {0.125f, 0.375f}};

static void pinwheel(int as_rectangles) {
  glColor3f(1.0f, 1.0f, 1.0f);
  glLineWidth(1.5f);
  for (int i = 0; i < 19; ++i) {
    glPushMatrix();
    glRotatef(360.0f * (GLfloat)i / 19.0f, 0.0f, 0.0f, 1.0f);
    if (as_rectangles) {
      /* The line from (0.25, 0.05) to (0.9, 0.2), 1.5 pixels wide. */
      const GLfloat dx = 0.65f, dy = 0.15f, length = sqrtf(dx * dx + dy * dy);
      const GLfloat nx = -dy / length * 0.75f * kPixel, ny = dx / length * 0.75f * kPixel;
      glBegin(GL_QUADS);
      glVertex2f(0.25f - nx, 0.05f - ny);
      glVertex2f(0.9f - nx, 0.2f - ny);
      glVertex2f(0.9f + nx, 0.2f + ny);
      glVertex2f(0.25f + nx, 0.05f + ny);
      glEnd();
    } else {
      glBegin(GL_LINES);
      glVertex2f(0.25f, 0.05f);
      glVertex2f(0.9f, 0.2f);
      glEnd();
    }
    glPopMatrix();
  }
}

static void fan(void) {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 19; ++i) {
    glColor3f((GLfloat)(i % 3 == 0), (GLfloat)(i % 3 == 1), (GLfloat)(i % 3 == 2));
    const GLfloat a = 6.2831853f * (GLfloat)i / 19.0f;
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.8f * cosf(a), 0.8f * sinf(a));
    glVertex2f(0.8f * cosf(a + 0.12f), 0.8f * sinf(a + 0.12f));
  }
  glEnd();
}

static void scene(int as_rectangles) {
  glPushMatrix();
  glTranslatef(-1.0f, 0.0f, 0.0f);
  pinwheel(as_rectangles);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.0f, 0.0f, 0.0f);
  fan();
  glPopMatrix();
}

static void display(void) {
  if (!reference) {
    if (multisample)
      glEnable(GL_MULTISAMPLE);
    else
      glDisable(GL_MULTISAMPLE);
    glClear(GL_COLOR_BUFFER_BIT);
    scene(0);
  } else if (!multisample) {
    glClear(GL_COLOR_BUFFER_BIT);
    scene(0);
  } else {
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int s = 0; s < 4; ++s) {
      glClear(GL_COLOR_BUFFER_BIT);
      glPushMatrix();
      glTranslatef(-kSamples[s][0] * kPixel, -kSamples[s][1] * kPixel, 0.0f);
      scene(1);
      glPopMatrix();
      glAccum(GL_ACCUM, 0.25f);
    }
    glAccum(GL_RETURN, 1.0f);
  }
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'm') {
    multisample = !multisample;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  GLint buffers = 0, samples = 0;
  int count = 0;
  glutInit(&argc, argv);
  reference = argc > 1 && strcmp(argv[1], "reference") == 0;
  int* values = glutGetModeValues(GLUT_MULTISAMPLE, &count);
  for (int i = 0; i < count; ++i)
    if (values[i] == 4) printf("4 samples a pixel offered\n");
  free(values);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | (reference ? GLUT_ACCUM : GLUT_MULTISAMPLE));
  glutInitWindowSize(400, 200);
  glutCreateWindow("multisample");
  glGetIntegerv(GL_SAMPLE_BUFFERS, &buffers);
  glGetIntegerv(GL_SAMPLES, &samples);
  printf("sample buffers %d, samples %d, GLUT_WINDOW_NUM_SAMPLES %d, GLUT_MULTISAMPLE %d\n",
         buffers, samples, glutGet(GLUT_WINDOW_NUM_SAMPLES), glutGet(GLUT_MULTISAMPLE));
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-2.0, 2.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
