/* A display list: a torus of quad strips made once into a list (its points by cos and sin in
 * double), called each frame; x and y turn it by 30 degrees about their axes, i resets it. */
#include <GL/freeglut.h>
#include <math.h>

static GLuint list;

static void torus(int sides, int rings) {
  const double two_pi = 2 * 3.14159265358979323846;
  for (int i = 0; i < sides; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= rings; ++j) {
      for (int k = 1; k >= 0; --k) {
        const double s = (i + k) % sides + 0.5, t = j % rings;
        const double x = (1 + 0.1 * cos(s * two_pi / sides)) * cos(t * two_pi / rings);
        const double y = (1 + 0.1 * cos(s * two_pi / sides)) * sin(t * two_pi / rings);
        const double z = 0.1 * sin(s * two_pi / sides);
        glVertex3f((GLfloat)x, (GLfloat)y, (GLfloat)z);
      }
    }
    glEnd();
  }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glCallList(list);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(30, (GLfloat)w / (GLfloat)h, 1.0, 100.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0, 0, 10, 0, 0, 0, 0, 1, 0);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  switch (key) {
    case 'x': glRotatef(30.0f, 1.0f, 0.0f, 0.0f); break;
    case 'y': glRotatef(30.0f, 0.0f, 1.0f, 0.0f); break;
    case 'i': glLoadIdentity(); gluLookAt(0, 0, 10, 0, 0, 0, 0, 1, 0); break;
    default: return;
  }
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(240, 240);
  glutCreateWindow("display list torus");
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  torus(8, 25);
  glEndList();
  glShadeModel(GL_FLAT);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
