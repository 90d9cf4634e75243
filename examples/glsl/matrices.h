/* The few 4×4 matrices the texts' shader programs build on the application's side (000's
 * mat.h: Perspective, Translate, RotateX/Y/Z, products), column-major as GLSL and
 * glUniformMatrix4fv(..., GL_FALSE, ...) take them: m[4 * column + row]. */
#ifndef FACET_EXAMPLES_GLSL_MATRICES_H
#define FACET_EXAMPLES_GLSL_MATRICES_H

#include <math.h>
#include <string.h>

typedef struct {
  float m[16];
} mat4;

static mat4 identity(void) {
  mat4 r;
  memset(&r, 0, sizeof r);
  r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.0f;
  return r;
}

static mat4 multiply(mat4 a, mat4 b) {
  mat4 r;
  int row, col, k;
  for (col = 0; col < 4; ++col)
    for (row = 0; row < 4; ++row) {
      float sum = 0.0f;
      for (k = 0; k < 4; ++k) sum += a.m[4 * k + row] * b.m[4 * col + k];
      r.m[4 * col + row] = sum;
    }
  return r;
}

/* fovy in degrees, as gluPerspective. */
static mat4 perspective(float fovy, float aspect, float near, float far) {
  const float f = 1.0f / (float)tan(fovy * 3.14159265358979 / 360.0);
  mat4 r;
  memset(&r, 0, sizeof r);
  r.m[0] = f / aspect;
  r.m[5] = f;
  r.m[10] = (far + near) / (near - far);
  r.m[11] = -1.0f;
  r.m[14] = 2.0f * far * near / (near - far);
  return r;
}

/* Degrees about x, y or z (axis 0, 1, 2). */
static mat4 rotate(int axis, float degrees) {
  const float a = degrees * 3.14159265358979f / 180.0f;
  const float c = (float)cos(a), s = (float)sin(a);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  mat4 r = identity();
  r.m[4 * i + i] = c;
  r.m[4 * i + j] = s;
  r.m[4 * j + i] = -s;
  r.m[4 * j + j] = c;
  return r;
}

static mat4 translate(float x, float y, float z) {
  mat4 r = identity();
  r.m[12] = x;
  r.m[13] = y;
  r.m[14] = z;
  return r;
}

#endif
