/* GL's per-vertex lighting (GL 1.5 §2.14) on six spheres, each in a viewport of its own: the
 * default light 0 on a shiny material; a local point light with attenuation and the local
 * viewer; a spot light; colour material (GL_AMBIENT_AND_DIFFUSE, then GL_DIFFUSE) from
 * per-vertex colours; glMaterial between glBegin and glEnd; a scaled sphere with GL_NORMALIZE,
 * and one with GL_RESCALE_NORMAL, flat shaded. Prints the light and material state read back. */
#include <math.h>

#include "window.h"

/* A unit sphere of quad strips with normals, `bands` around each way. */
static void sphere(int bands, int colored, int material_per_band) {
  int i, j;
  for (i = 0; i < bands; ++i) {
    float t0 = 3.14159265f * (float)i / (float)bands, t1 = 3.14159265f * (float)(i + 1) / (float)bands;
    if (material_per_band) {
      GLfloat d[4] = {0.3f + 0.7f * (float)i / (float)bands, 0.4f, 1.0f - 0.6f * (float)i / (float)bands, 1};
      glBegin(GL_QUAD_STRIP);
      glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    } else {
      glBegin(GL_QUAD_STRIP);
    }
    for (j = 0; j <= bands; ++j) {
      float p = 6.2831853f * (float)j / (float)bands;
      float x0 = sinf(t0) * cosf(p), y0 = cosf(t0), z0 = sinf(t0) * sinf(p);
      float x1 = sinf(t1) * cosf(p), y1 = cosf(t1), z1 = sinf(t1) * sinf(p);
      if (colored) glColor3f(0.5f + 0.5f * x0, 0.5f + 0.5f * y0, 0.5f + 0.5f * z0);
      glNormal3f(x0, y0, z0);
      glVertex3f(x0, y0, z0);
      if (colored) glColor3f(0.5f + 0.5f * x1, 0.5f + 0.5f * y1, 0.5f + 0.5f * z1);
      glNormal3f(x1, y1, z1);
      glVertex3f(x1, y1, z1);
    }
    glEnd();
  }
}

static void cell(int k) {
  glViewport((k % 3) * 160, (k / 3) * 160, 160, 160);
}

void init(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 2, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
}

void display(void) {
  GLfloat white[4] = {1, 1, 1, 1}, red[4] = {0.8f, 0.1f, 0.1f, 1}, spec[4] = {0.9f, 0.9f, 0.9f, 1};
  GLfloat blue[4] = {0.2f, 0.3f, 0.9f, 1}, dim[4] = {0.1f, 0.1f, 0.1f, 1};
  GLfloat point[4] = {1.5f, 1.5f, 2.5f, 1}, spot_at[4] = {0, 0, 3, 1}, spot_dir[3] = {0, 0, -1};
  GLfloat v[4];
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* 1: light 0 as GL makes it, a shiny red material. */
  cell(0);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  sphere(24, 0, 0);

  /* 2: a local point light with attenuation, seen by a local viewer. */
  cell(1);
  glDisable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT1, GL_POSITION, point);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT1, GL_SPECULAR, white);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  sphere(24, 0, 0);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glDisable(GL_LIGHT1);

  /* 3: a spot light straight at the sphere, with a dim global ambient. */
  cell(2);
  glEnable(GL_LIGHT2);
  glLightfv(GL_LIGHT2, GL_POSITION, spot_at);
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, spot_dir);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 12);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 8);
  glLightfv(GL_LIGHT2, GL_DIFFUSE, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
  sphere(32, 0, 0);
  glDisable(GL_LIGHT2);

  /* 4: colour material, ambient and diffuse from the vertices' colours, then diffuse alone. */
  cell(3);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glPushMatrix();
  glTranslatef(-0.4f, 0, 0);
  glScalef(0.6f, 0.6f, 0.6f);
  glEnable(GL_NORMALIZE);
  sphere(16, 1, 0);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glTranslatef(1.4f, 0, 0);
  sphere(16, 1, 0);
  glDisable(GL_NORMALIZE);
  glPopMatrix();
  glDisable(GL_COLOR_MATERIAL);

  /* 5: glMaterial between glBegin and glEnd, band by band. */
  cell(4);
  sphere(12, 0, 1);

  /* 6: a flattened sphere, normals rescaled, flat shaded. */
  cell(5);
  glShadeModel(GL_FLAT);
  glEnable(GL_RESCALE_NORMAL);
  glPushMatrix();
  glScalef(0.8f, 0.8f, 0.8f);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  sphere(10, 0, 0);
  glPopMatrix();
  glShadeModel(GL_SMOOTH);

  glGetLightfv(GL_LIGHT1, GL_POSITION, v);
  printf("light 1 position (eye): %.4g %.4g %.4g %.4g\n", v[0], v[1], v[2], v[3]);
  glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, v);
  printf("light 2 cutoff: %.4g\n", v[0]);
  glGetMaterialfv(GL_FRONT, GL_SPECULAR, v);
  printf("front specular: %.4g %.4g %.4g %.4g\n", v[0], v[1], v[2], v[3]);
  glGetMaterialfv(GL_BACK, GL_SHININESS, v);
  printf("back shininess: %.4g\n", v[0]);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1);
  glMaterialf(GL_FRONT, GL_SHININESS, 200);
  glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, white);
  glLightf(GL_LIGHT0, GL_DIFFUSE, 1);
  print_errors("bad lights and materials");
  glFlush();
}

int main(int argc, char** argv) {
  struct window w = {480, 320, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
