/* Pixel rectangles: an image made in the program drawn with glDrawPixels at a raster
 * position, then zoomed (glPixelZoom 2, 1.4) and flipped (−1, 1); a region of the frame buffer
 * copied with glCopyPixels; a 10 x 12 bitmap (the red book's F) drawn with glBitmap, moving
 * the raster position on each time. Key z changes the zoom to 0.6 and 0.42. (Zooms chosen so
 * that no pixel centre lies on the edge of a zoomed pixel, where GL leaves the choice to
 * rounding.) */
#include <GL/freeglut.h>

enum { kW = 32, kH = 24 };
static GLubyte image[kH][kW][3];
static GLfloat zoom = 2.0f;
static const GLubyte letter_f[24] = {0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00,
                                     0xc0, 0x00, 0xff, 0x00, 0xff, 0x00, 0xc0, 0x00,
                                     0xc0, 0x00, 0xc0, 0x00, 0xff, 0xc0, 0xff, 0xc0};

static void make_image(void) {
  for (int i = 0; i < kH; ++i)
    for (int j = 0; j < kW; ++j) {
      image[i][j][0] = (GLubyte)(j * 8);
      image[i][j][1] = (GLubyte)(i * 10);
      image[i][j][2] = (GLubyte)((((i & 4) == 0) ^ ((j & 4) == 0)) ? 255 : 0);
    }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelZoom(1.0f, 1.0f);
  glRasterPos2i(10, 10);
  glDrawPixels(kW, kH, GL_RGB, GL_UNSIGNED_BYTE, image);
  glPixelZoom(zoom, zoom * 0.7f);
  glRasterPos2i(60, 10);
  glDrawPixels(kW, kH, GL_RGB, GL_UNSIGNED_BYTE, image);
  glPixelZoom(-1.0f, 1.0f);
  glRasterPos2i(180, 10);
  glDrawPixels(kW, kH, GL_RGB, GL_UNSIGNED_BYTE, image);
  glPixelZoom(1.0f, 1.0f);
  glRasterPos2i(200, 60);
  glCopyPixels(10, 10, 20, 16, GL_COLOR);
  glColor3f(1.0f, 1.0f, 0.0f);
  glRasterPos2i(20, 80);
  for (int i = 0; i < 5; ++i) glBitmap(10, 12, 0.0f, 0.0f, 11.0f, 2.0f, letter_f);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'z') {
    zoom = 0.6f;
    glutPostRedisplay();
  }
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(256, 128);
  glutCreateWindow("pixel rectangles");
  make_image();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glClearColor(0.2f, 0.0f, 0.2f, 0.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
