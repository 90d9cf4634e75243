/* GLU's tessellator: a rectangle with a triangular hole (the odd winding rule) and a
 * self-crossing five-pointed star (the positive rule), each tessellated into GL primitives
 * through callbacks and compiled into a display list. */
#include <GL/freeglut.h>

static GLuint lists;

static void GLAPIENTRY begin(GLenum which) { glBegin(which); }
static void GLAPIENTRY end(void) { glEnd(); }
static void GLAPIENTRY vertex(void* data) {
  const GLdouble* p = (const GLdouble*)data;
  glColor3dv(p + 3);
  glVertex3dv(p);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(lists);
  glCallList(lists + 1);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
}

int main(int argc, char** argv) {
  static GLdouble rect[4][6] = {{50, 50, 0, 1, 1, 1}, {200, 50, 0, 1, 1, 1},
                                {200, 200, 0, 1, 1, 1}, {50, 200, 0, 1, 1, 1}};
  static GLdouble hole[3][6] = {{75, 75, 0, 1, 1, 1}, {125, 175, 0, 1, 1, 1},
                                {175, 75, 0, 1, 1, 1}};
  static GLdouble star[5][6] = {{250, 50, 0, 1, 0, 1}, {325, 200, 0, 1, 1, 0},
                                {400, 50, 0, 0, 1, 1}, {250, 150, 0, 1, 0, 0},
                                {400, 150, 0, 0, 1, 0}};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(450, 250);
  glutCreateWindow("tessellation");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  lists = glGenLists(2);
  GLUtesselator* t = gluNewTess();
  gluTessCallback(t, GLU_TESS_BEGIN, (void(GLAPIENTRY*)(void))begin);
  gluTessCallback(t, GLU_TESS_VERTEX, (void(GLAPIENTRY*)(void))vertex);
  gluTessCallback(t, GLU_TESS_END, (void(GLAPIENTRY*)(void))end);
  glNewList(lists, GL_COMPILE);
  glShadeModel(GL_FLAT);
  gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  gluTessBeginPolygon(t, NULL);
  gluTessBeginContour(t);
  for (int i = 0; i < 4; ++i) gluTessVertex(t, rect[i], rect[i]);
  gluTessEndContour(t);
  gluTessBeginContour(t);
  for (int i = 0; i < 3; ++i) gluTessVertex(t, hole[i], hole[i]);
  gluTessEndContour(t);
  gluTessEndPolygon(t);
  glEndList();
  glNewList(lists + 1, GL_COMPILE);
  glShadeModel(GL_SMOOTH);
  gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
  gluTessBeginPolygon(t, NULL);
  gluTessBeginContour(t);
  for (int i = 0; i < 5; ++i) gluTessVertex(t, star[i], star[i]);
  gluTessEndContour(t);
  gluTessEndPolygon(t);
  glEndList();
  gluDeleteTess(t);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
