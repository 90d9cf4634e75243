/* Sampler objects: one mipmapped texture sampled through three samplers that replace its own
 * nearest, repeating state — trilinear with a bias, clamped to a border colour, mirrored with
 * a level-of-detail range — on a floor in perspective, by the fixed-function pipeline and by a
 * GLSL program reading two units at once; then the sampler unbound (the texture's own state),
 * deleted while bound, and the parameter queries and errors printed. */
#include "shaders.h"
#include "window.h"

static GLuint texture, samplers[3], two_units;

static const char* two_vs =
    "varying vec2 uv;\n"
    "void main() { uv = gl_MultiTexCoord0.st; gl_Position = ftransform(); }\n";
static const char* two_fs =
    "uniform sampler2D a, b;\n"
    "varying vec2 uv;\n"
    "void main() { gl_FragColor = mix(texture2D(a, uv * 3.0), texture2D(b, uv * 3.0 - 1.0), 0.5); }\n";

void init(void) {
  static GLubyte checker[32 * 32 * 4];
  static const GLfloat border[4] = {0.9f, 0.2f, 0.6f, 1};
  GLint value = 0;
  GLfloat f[4] = {0, 0, 0, 0};
  int x, y;
  for (y = 0; y < 32; ++y)
    for (x = 0; x < 32; ++x) {
      GLubyte* p = checker + 4 * (y * 32 + x);
      const int on = ((x / 4) + (y / 4)) % 2;
      p[0] = on ? 240 : 20;
      p[1] = on ? 220 : (GLubyte)(x * 8);
      p[2] = on ? 60 : (GLubyte)(y * 8);
      p[3] = 255;
    }
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  glGenSamplers(3, samplers);
  glSamplerParameteri(samplers[0], GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glSamplerParameteri(samplers[0], GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameterf(samplers[0], GL_TEXTURE_LOD_BIAS, 0.5f);
  glSamplerParameteri(samplers[1], GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glSamplerParameteri(samplers[1], GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  glSamplerParameterfv(samplers[1], GL_TEXTURE_BORDER_COLOR, border);
  glSamplerParameteri(samplers[1], GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(samplers[2], GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  glSamplerParameteri(samplers[2], GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
  glSamplerParameteri(samplers[2], GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glSamplerParameterf(samplers[2], GL_TEXTURE_MIN_LOD, 1.0f);
  glSamplerParameterf(samplers[2], GL_TEXTURE_MAX_LOD, 2.5f);
  print_errors("parameters");

  glGetSamplerParameteriv(samplers[0], GL_TEXTURE_MIN_FILTER, &value);
  printf("min filter: 0x%04x\n", value);
  glGetSamplerParameterfv(samplers[1], GL_TEXTURE_BORDER_COLOR, f);
  printf("border: %g %g %g %g\n", f[0], f[1], f[2], f[3]);
  glGetSamplerParameterfv(samplers[2], GL_TEXTURE_MAX_LOD, f);
  printf("max lod: %g\n", f[0]);
  glGetSamplerParameteriv(samplers[2], GL_TEXTURE_WRAP_R, &value);
  printf("wrap r: 0x%04x\n", value);
  printf("is sampler: %d %d\n", glIsSampler(samplers[1]), glIsSampler(77));

  /* Misuse. */
  glSamplerParameteri(samplers[0], GL_TEXTURE_BASE_LEVEL, 1);
  print_errors("a texture's own parameter");
  glSamplerParameteri(samplers[0], GL_TEXTURE_MIN_FILTER, GL_RED);
  print_errors("a bad filter");
  glBindSampler(0, 77);
  print_errors("an unknown sampler");
  glBindSampler(1000, samplers[0]);
  print_errors("a unit past the last");

  two_units = program(two_vs, two_fs);
  glUseProgram(two_units);
  glUniform1i(glGetUniformLocation(two_units, "a"), 0);
  glUniform1i(glGetUniformLocation(two_units, "b"), 1);
  glUseProgram(0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, texture);
  glActiveTexture(GL_TEXTURE0);
  print_errors("init");
}

static void floor_quad(void) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(-1, -1, -1);
  glTexCoord2f(4, 0);
  glVertex3f(1, -1, -1);
  glTexCoord2f(4, 4);
  glVertex3f(1, -1, -8);
  glTexCoord2f(0, 4);
  glVertex3f(-1, -1, -8);
  glEnd();
}

static void cell(int k) {
  glViewport((k % 3) * 120, (k / 3) * 120, 120, 120);
}

void display(void) {
  GLint value = -1;
  int k;
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0.4f, 0);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  /* The texture's own state, then each sampler's. */
  for (k = 0; k < 4; ++k) {
    glBindSampler(0, k == 0 ? 0 : samplers[k - 1]);
    cell(k);
    floor_quad();
  }
  glGetIntegerv(GL_SAMPLER_BINDING, &value);
  printf("bound: %d\n", value == (GLint)samplers[2]);
  /* Two units, two samplers, one program. */
  glBindSampler(0, samplers[0]);
  glBindSampler(1, samplers[1]);
  glUseProgram(two_units);
  cell(4);
  floor_quad();
  glUseProgram(0);
  /* A bound sampler deleted: the unit samples with the texture's state again. */
  glDeleteSamplers(1, &samplers[0]);
  glGetIntegerv(GL_SAMPLER_BINDING, &value);
  printf("after delete: %d\n", value);
  cell(5);
  floor_quad();
  glDisable(GL_TEXTURE_2D);
  print_errors("display");
}

int main(int argc, char** argv) {
  struct window w = {360, 240, 0, 0, 0};
  return run_window(argc, argv, w, init, display);
}
