/* Materials on teapots: a 4 x 3 grid of glutSolidTeapot, each with its own ambient, diffuse and
 * specular reflectances and shininess (brass, chrome, jade, ruby, ...), under one directional
 * light with a global ambient term and a local viewer. */
#include <GL/freeglut.h>

static const GLfloat materials[12][10] = {
    /* ambient rgb, diffuse rgb, specular rgb, shininess (0-1, times 128) */
    {0.33f, 0.22f, 0.03f, 0.78f, 0.57f, 0.11f, 0.99f, 0.94f, 0.81f, 0.22f},   /* brass */
    {0.21f, 0.13f, 0.05f, 0.71f, 0.43f, 0.18f, 0.39f, 0.27f, 0.17f, 0.2f},    /* bronze */
    {0.25f, 0.25f, 0.25f, 0.4f, 0.4f, 0.4f, 0.77f, 0.77f, 0.77f, 0.6f},       /* chrome */
    {0.19f, 0.07f, 0.02f, 0.7f, 0.27f, 0.08f, 0.26f, 0.14f, 0.09f, 0.1f},     /* copper */
    {0.25f, 0.2f, 0.07f, 0.75f, 0.61f, 0.23f, 0.63f, 0.56f, 0.37f, 0.4f},     /* gold */
    {0.19f, 0.19f, 0.19f, 0.51f, 0.51f, 0.51f, 0.51f, 0.51f, 0.51f, 0.4f},    /* silver */
    {0.02f, 0.17f, 0.02f, 0.08f, 0.61f, 0.08f, 0.63f, 0.73f, 0.63f, 0.6f},    /* emerald */
    {0.14f, 0.22f, 0.16f, 0.54f, 0.89f, 0.63f, 0.32f, 0.32f, 0.32f, 0.1f},    /* jade */
    {0.17f, 0.01f, 0.01f, 0.61f, 0.04f, 0.04f, 0.73f, 0.63f, 0.63f, 0.6f},    /* ruby */
    {0.1f, 0.19f, 0.17f, 0.4f, 0.74f, 0.69f, 0.3f, 0.31f, 0.31f, 0.1f},       /* turquoise */
    {0.0f, 0.0f, 0.0f, 0.01f, 0.01f, 0.01f, 0.5f, 0.5f, 0.5f, 0.25f},         /* black plastic */
    {0.05f, 0.05f, 0.0f, 0.5f, 0.5f, 0.4f, 0.7f, 0.7f, 0.04f, 0.08f},         /* yellow rubber */
};

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int i = 0; i < 12; ++i) {
    const GLfloat* m = materials[i];
    GLfloat ambient[4] = {m[0], m[1], m[2], 1}, diffuse[4] = {m[3], m[4], m[5], 1},
            specular[4] = {m[6], m[7], m[8], 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, m[9] * 128.0f);
    glPushMatrix();
    glTranslatef(2.0f + 4.0f * (float)(i % 4), 2.5f + 4.0f * (float)(i / 4), 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTeapot(1.1);
    glPopMatrix();
  }
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 16.0, 0.0, 16.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {0.0f, 3.0f, 3.0f, 0.0f};
  static const GLfloat ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat model_ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(480, 360);
  glutCreateWindow("teapots");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glFrontFace(GL_CW); /* GLUT's teapot is wound clockwise */
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  glEnable(GL_DEPTH_TEST);
  glutMainLoop();
  return 0;
}
