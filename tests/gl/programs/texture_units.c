/* Texture units and generated coordinates (GL 1.5 §2.11.4, §3.8.13–3.8.16, §3.9): a lit,
 * textured sphere with a separate specular colour; a sphere-mapped one; eye- and object-linear
 * stripes; two units multiplied, then combined by GL_INTERPOLATE and GL_DOT3_RGB; the texture
 * matrix; a 3D texture; a cube map looked up by the reflection vector; a texture copied from
 * the framebuffer; the colour sum of a secondary colour. Then the state read back. */
#define GL_GLEXT_PROTOTYPES
#include <math.h>
#include <string.h>

#include "window.h"

#define SIZE 64

static GLuint tex[8];

static void sphere(float radius, int slices, int stacks) {
  int i, j;
  for (i = 0; i < stacks; ++i) {
    const float a0 = 3.14159265f * ((float)i / (float)stacks - 0.5f);
    const float a1 = 3.14159265f * ((float)(i + 1) / (float)stacks - 0.5f);
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= slices; ++j) {
      const float b = 2 * 3.14159265f * (float)j / (float)slices;
      const float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
      const float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
      glNormal3f(x1, y1, z1);
      glTexCoord2f((float)j / (float)slices, (float)(i + 1) / (float)stacks);
      glVertex3f(radius * x1, radius * y1, radius * z1);
      glNormal3f(x0, y0, z0);
      glTexCoord2f((float)j / (float)slices, (float)i / (float)stacks);
      glVertex3f(radius * x0, radius * y0, radius * z0);
    }
    glEnd();
  }
}

/* The viewport of cell (i, j) of a 4 × 3 grid, a perspective view of the origin. */
static void view(int i, int j) {
  glViewport(i * SIZE, j * SIZE, SIZE, SIZE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
}

static void square(void) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(-1, -1);
  glTexCoord2f(1, 0);
  glVertex2f(1, -1);
  glTexCoord2f(1, 1);
  glVertex2f(1, 1);
  glTexCoord2f(0, 1);
  glVertex2f(-1, 1);
  glEnd();
}

static void image(GLubyte* out, int n, int kind) {
  int x, y;
  for (y = 0; y < n; ++y)
    for (x = 0; x < n; ++x) {
      GLubyte* p = out + 4 * (y * n + x);
      if (kind == 0) { /* bricks */
        const int mortar = (y % 8 == 0) || ((x + (y / 8 % 2) * 8) % 16 == 0);
        p[0] = mortar ? 200 : (GLubyte)(150 + (x * 7 + y * 3) % 40);
        p[1] = mortar ? 200 : 60;
        p[2] = mortar ? 190 : 40;
      } else if (kind == 1) { /* a bright spot on dark blue: an environment */
        const float dx = (float)x / (float)n - 0.35f, dy = (float)y / (float)n - 0.65f;
        const float d = sqrtf(dx * dx + dy * dy);
        p[0] = (GLubyte)(d < 0.15f ? 255 : 40);
        p[1] = (GLubyte)(d < 0.15f ? 250 : 60 + y * 2);
        p[2] = (GLubyte)(d < 0.15f ? 220 : 140 + x);
      } else { /* a normal map of bumps, (n + 1) / 2 */
        const float u = (float)(x % 16) / 8.0f - 1, v = (float)(y % 16) / 8.0f - 1;
        const float h = 1 - u * u - v * v;
        const float nz = h > 0 ? sqrtf(h) : 0;
        p[0] = (GLubyte)(127.5f + 127 * (h > 0 ? u : 0));
        p[1] = (GLubyte)(127.5f + 127 * (h > 0 ? v : 0));
        p[2] = (GLubyte)(127.5f + 127 * (h > 0 ? nz : 1));
      }
      p[3] = (GLubyte)(255 - x);
    }
}

static void texture_2d(GLuint name, const GLubyte* pixels, int n, GLenum filter) {
  glBindTexture(GL_TEXTURE_2D, name);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)filter);
}

void init(void) {
  static GLubyte pixels[64 * 64 * 4], volume[8 * 8 * 8 * 3], face[16 * 16 * 3];
  static const GLfloat white[4] = {1, 1, 1, 1}, light[4] = {1, 1, 2, 0};
  int i, f;
  glClearColor(0.1f, 0.1f, 0.12f, 1);
  glEnable(GL_DEPTH_TEST);
  glGenTextures(8, tex);
  image(pixels, 64, 0);
  texture_2d(tex[0], pixels, 64, GL_LINEAR);
  image(pixels, 64, 1);
  texture_2d(tex[1], pixels, 64, GL_LINEAR);
  image(pixels, 32, 2);
  texture_2d(tex[2], pixels, 32, GL_NEAREST);
  /* 3: a 3D texture of coloured cells. */
  for (i = 0; i < 8 * 8 * 8; ++i) {
    volume[3 * i] = (GLubyte)((i % 8) * 32);
    volume[3 * i + 1] = (GLubyte)((i / 8 % 8) * 32);
    volume[3 * i + 2] = (GLubyte)((i / 64) * 32);
  }
  glBindTexture(GL_TEXTURE_3D, tex[3]);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, volume);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  /* 4: a cube map, each face its own colour with a grid. */
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[4]);
  for (f = 0; f < 6; ++f) {
    for (i = 0; i < 16 * 16; ++i) {
      const int grid = (i % 16) % 4 == 0 || (i / 16) % 4 == 0;
      face[3 * i] = (GLubyte)(grid ? 255 : (f & 1) * 200 + 30);
      face[3 * i + 1] = (GLubyte)(grid ? 255 : (f & 2) * 100 + 30);
      face[3 * i + 2] = (GLubyte)(grid ? 255 : (f & 4) * 50 + 30);
    }
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGB, 16, 16, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, face);
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
}

void display(void) {
  static const GLfloat s_plane[4] = {1.5f, 0, 0.5f, 0}, t_plane[4] = {0, 1.5f, 0, 0};
  static const GLfloat half[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  GLint v[4];
  GLfloat f[4];
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* (0, 0): lit and textured (MODULATE), the specular colour added after the texture. */
  view(0, 0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  sphere(1, 16, 12);
  /* (1, 0): the same with the specular colour in the primary one, modulated by the texture. */
  view(1, 0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  sphere(1, 16, 12);
  glDisable(GL_LIGHTING);

  /* (2, 0): sphere-mapped. */
  view(2, 0);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  sphere(1, 16, 12);

  /* (3, 0): object-linear s and eye-linear t, on a rotated sphere. */
  view(3, 0);
  glRotatef(30, 0, 1, 0);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_T, GL_EYE_PLANE, t_plane);
  sphere(1, 16, 12);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);

  /* (0, 1): two units, the bricks times the environment. */
  view(0, 1);
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE0);
  glBegin(GL_QUADS);
  glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
  glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
  glVertex2f(-1, -1);
  glMultiTexCoord2f(GL_TEXTURE0, 2, 0);
  glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
  glVertex2f(1, -1);
  glMultiTexCoord2f(GL_TEXTURE0, 2, 2);
  glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
  glVertex2f(1, 1);
  glMultiTexCoord2f(GL_TEXTURE0, 0, 2);
  glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
  glVertex2f(-1, 1);
  glEnd();

  /* (1, 1): unit 1 combines: INTERPOLATE between the units' texels by the constant's alpha,
   * the alpha from unit 0's texel alone. */
  view(1, 1);
  glActiveTexture(GL_TEXTURE1);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE0);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, half);
  glActiveTexture(GL_TEXTURE0);
  square();

  /* (2, 1): DOT3 bump lighting: unit 0 the normal map, combined with a light direction in
   * the primary colour, unit 1 modulating by the bricks with a scale of 2. */
  view(2, 1);
  glBindTexture(GL_TEXTURE_2D, tex[2]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_COLOR);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2);
  glActiveTexture(GL_TEXTURE0);
  glColor3f(0.75f, 0.65f, 0.9f); /* the light direction, (l + 1) / 2 */
  square();
  glColor3f(1, 1, 1);
  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  /* (3, 1): the texture matrix turns and scales the coordinates. */
  view(3, 1);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0);
  glRotatef(30, 0, 0, 1);
  glScalef(1.5f, 1.5f, 1);
  glMatrixMode(GL_MODELVIEW);
  square();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_2D);

  /* (0, 2): a 3D texture through object-linear s, t and r on a sphere. */
  view(0, 2);
  glRotatef(20, 1, 1, 0);
  glEnable(GL_TEXTURE_3D);
  glBindTexture(GL_TEXTURE_3D, tex[3]);
  {
    static const GLfloat ps[4] = {0.5f, 0, 0, 0.5f}, pt[4] = {0, 0.5f, 0, 0.5f},
                         pr[4] = {0, 0, 0.5f, 0.5f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
    glTexGenfv(GL_R, GL_OBJECT_PLANE, pr);
  }
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
  sphere(1, 16, 12);
  glDisable(GL_TEXTURE_3D);

  /* (1, 2): the cube map by the reflection vector. */
  view(1, 2);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[4]);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  sphere(1, 24, 16);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);

  /* (2, 2): the secondary colour summed after texturing (GL_COLOR_SUM). */
  view(2, 2);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_COLOR_SUM);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glBegin(GL_QUADS);
  glSecondaryColor3f(0, 0, 0);
  glTexCoord2f(0, 0);
  glVertex2f(-1, -1);
  glSecondaryColor3f(0.6f, 0, 0);
  glTexCoord2f(1, 0);
  glVertex2f(1, -1);
  glSecondaryColor3f(0, 0.6f, 0.6f);
  glTexCoord2f(1, 1);
  glVertex2f(1, 1);
  glSecondaryColor3f(0, 0, 0.3f);
  glTexCoord2f(0, 1);
  glVertex2f(-1, 1);
  glEnd();
  glDisable(GL_COLOR_SUM);

  /* (3, 2): cell (0, 0) copied into a texture, shown upside down. */
  view(3, 2);
  glBindTexture(GL_TEXTURE_2D, tex[5]);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, SIZE, SIZE, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, SIZE, SIZE, 16, 16);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glRotatef(180, 0, 0, 1);
  glScalef(0.9f, 0.9f, 1); /* keeps texel boundaries off pixel centres */
  square();
  glDisable(GL_TEXTURE_2D);

  /* The state. */
  glActiveTexture(GL_TEXTURE1);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &v[0]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE2_RGB, &v[1]);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, f);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &v[2]);
  printf("unit 1: combine 0x%04x source2 0x%04x scale %.1f active 0x%04x\n", v[0], v[1], f[0],
         v[2]);
  glActiveTexture(GL_TEXTURE0);
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &v[0]);
  glGetTexGenfv(GL_T, GL_EYE_PLANE, f);
  printf("gen s 0x%04x, t's eye plane %.3f %.3f %.3f %.3f\n", v[0], f[0], f[1], f[2], f[3]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[1]);
  printf("copied: %d wide, format 0x%04x\n", v[0], v[1]);
  glPushAttrib(GL_TEXTURE_BIT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glEnable(GL_TEXTURE_2D);
  glPopAttrib();
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v[0]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v[1]);
  printf("after pop: filter 0x%04x env 0x%04x enabled %d\n", v[0], v[1],
         glIsEnabled(GL_TEXTURE_2D));
  print_errors("state");
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  print_errors("sphere map for r");
  glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 3);
  print_errors("scale 3");
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR);
  print_errors("colour operand for alpha");
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);
  print_errors("dot3 for alpha");
}

int main(int argc, char** argv) {
  struct window w = {4 * SIZE, 3 * SIZE, 24, 0, 0};
  return run_window(argc, argv, w, init, display);
}
