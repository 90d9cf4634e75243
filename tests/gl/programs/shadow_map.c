/* Depth textures and their comparison (GL 1.4's ARB_depth_texture and ARB_shadow), as the red
 * book's shadowmap.c uses them: the scene drawn from the light, its depth buffer copied into a
 * depth texture, then the scene drawn from the eye with eye-linear texture coordinates in the
 * light's clip space, the texture comparing each r with the depth the light saw — nearest and
 * linear (percentage-closer) filtering, each depth texture mode; and depth images loaded,
 * read back and refused where they do not belong. */
#define GL_GLEXT_PROTOTYPES
#include "window.h"

#define SIZE 128

static GLuint shadow;
static GLfloat light_matrix[16];

static void scene(void) {
  /* The ground, and a box standing above it. */
  glNormal3f(0, 1, 0);
  glBegin(GL_QUADS);
  glVertex3f(-3, 0, -3);
  glVertex3f(-3, 0, 3);
  glVertex3f(3, 0, 3);
  glVertex3f(3, 0, -3);
  glEnd();
  glPushMatrix();
  glTranslatef(0.3f, 1.2f, 0.2f);
  glRotatef(30, 0, 1, 0);
  glBegin(GL_QUADS);
  glNormal3f(0, 1, 0);
  glVertex3f(-0.7f, 0.5f, -0.7f);
  glVertex3f(-0.7f, 0.5f, 0.7f);
  glVertex3f(0.7f, 0.5f, 0.7f);
  glVertex3f(0.7f, 0.5f, -0.7f);
  glNormal3f(0, -1, 0);
  glVertex3f(-0.7f, -0.5f, -0.7f);
  glVertex3f(0.7f, -0.5f, -0.7f);
  glVertex3f(0.7f, -0.5f, 0.7f);
  glVertex3f(-0.7f, -0.5f, 0.7f);
  glNormal3f(0, 0, 1);
  glVertex3f(-0.7f, -0.5f, 0.7f);
  glVertex3f(0.7f, -0.5f, 0.7f);
  glVertex3f(0.7f, 0.5f, 0.7f);
  glVertex3f(-0.7f, 0.5f, 0.7f);
  glNormal3f(1, 0, 0);
  glVertex3f(0.7f, -0.5f, 0.7f);
  glVertex3f(0.7f, -0.5f, -0.7f);
  glVertex3f(0.7f, 0.5f, -0.7f);
  glVertex3f(0.7f, 0.5f, 0.7f);
  glEnd();
  glPopMatrix();
}

static void light_view(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3.2, 3.2, -3.2, 3.2, 1, 12);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(2.5, 6, 3, 0, 0, 0, 0, 1, 0);
}

static void eye_view(int cell) {
  glViewport(cell * SIZE, 0, SIZE, SIZE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50, 1, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(-2, 4, 6, 0, 0.5, 0, 0, 1, 0);
}

void init(void) {
  static const GLfloat light[4] = {2.5f, 6, 3, 0};
  glClearColor(0.2f, 0.2f, 0.3f, 1);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, light);

  /* The light's view: its depths into the texture. */
  glViewport(0, 0, SIZE, SIZE);
  light_view();
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2, 4);
  scene();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glGenTextures(1, &shadow);
  glBindTexture(GL_TEXTURE_2D, shadow);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, SIZE, SIZE, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);

  /* Object to the light's window coordinates in [0, 1]: bias · projection · view. */
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.5f);
  glScalef(0.5f, 0.5f, 0.5f);
  glOrtho(-3.2, 3.2, -3.2, 3.2, 1, 12);
  gluLookAt(2.5, 6, 3, 0, 0, 0, 0, 1, 0);
  glGetFloatv(GL_MODELVIEW_MATRIX, light_matrix);
  glPopMatrix();
}

/* Eye-linear planes, given under the eye's view, so that (s, t, r, q) = light_matrix · object. */
static void shadow_coordinates(void) {
  static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
  static const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                 GL_TEXTURE_GEN_Q};
  int i;
  for (i = 0; i < 4; ++i) {
    const GLfloat plane[4] = {light_matrix[i], light_matrix[4 + i], light_matrix[8 + i],
                              light_matrix[12 + i]};
    glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(coords[i], GL_EYE_PLANE, plane);
    glEnable(gens[i]);
  }
}

void display(void) {
  static const GLfloat depths[4] = {0.1f, 0.3f, 0.55f, 0.9f};
  GLfloat back[4];
  GLint bits;
  GLuint other;
  int k;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  /* Left: nearest; middle: linear (four comparisons weighed); right: the intensity mode
   * through GL_REPLACE, unlit, with GL_GEQUAL (the lit parts dark). */
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  eye_view(0);
  shadow_coordinates();
  glColor3f(0.9f, 0.8f, 0.6f);
  scene();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  eye_view(1);
  shadow_coordinates();
  scene();
  glDisable(GL_LIGHTING);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  eye_view(2);
  shadow_coordinates();
  scene();
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glDisable(GL_TEXTURE_GEN_Q);
  glDisable(GL_TEXTURE_2D);

  /* The depth texture's state. */
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &bits);
  printf("copied depth texture: %d bits\n", bits);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &bits);
  printf("mode is intensity: %d\n", bits == GL_INTENSITY);
  print_errors("drawing");

  /* Depth images of each size, read back. */
  glGenTextures(1, &other);
  glBindTexture(GL_TEXTURE_2D, other);
  {
    static const GLenum formats[4] = {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16,
                                      GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
    for (k = 0; k < 4; ++k) {
      GLint red;
      glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[k], 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                   depths);
      glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &bits);
      glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &red);
      glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back);
      printf("format %d: %d depth bits, %d red; back %.5f %.5f %.5f %.5f\n", k, bits, red,
             back[0], back[1], back[2], back[3]);
    }
  }
  print_errors("depth images");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  print_errors("a colour texture from depths");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_RGBA, GL_FLOAT, depths);
  print_errors("a depth texture from colours");
  glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 1, 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
               depths);
  print_errors("a 3D depth texture");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LINEAR);
  print_errors("a bad compare mode");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NEVER);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &bits);
  printf("compare func never: %d\n", bits == GL_NEVER);
  print_errors("after");
}

int main(int argc, char** argv) {
  struct window w = {3 * SIZE, SIZE, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
