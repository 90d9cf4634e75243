/* Textures in GLSL shaders, in four cells: a mipmapped checkerboard on a floor seen in
 * perspective (texture2D's implicit level of detail, from the derivatives of the coordinates),
 * a cube map looked up by a direction (textureCube); a lookup at an explicit level and a
 * projective one (GLSL 1.30's textureLod in the vertex shader, textureProj), and an antialiased grid by
 * fwidth with a shadow-map comparison (shadow2D). */
#include <math.h>

#include "shaders.h"
#include "window.h"

static GLuint floor_program, cube_program, lod_program, grid_program;
static GLuint textures[3];

static const char* floor_vs =
    "varying vec2 uv;\n"
    "void main() { uv = gl_MultiTexCoord0.st; gl_Position = ftransform(); }\n";
static const char* floor_fs =
    "uniform sampler2D checker;\n"
    "varying vec2 uv;\n"
    "void main() { gl_FragColor = texture2D(checker, uv * 8.0); }\n";

static const char* cube_vs =
    "varying vec3 direction;\n"
    "void main() { direction = gl_Vertex.xyz + vec3(0.0, 0.0, 0.8); gl_Position = ftransform(); }\n";
static const char* cube_fs =
    "uniform samplerCube sky;\n"
    "varying vec3 direction;\n"
    "void main() { gl_FragColor = textureCube(sky, direction); }\n";

static const char* lod_vs =
    "#version 130\n"
    "uniform sampler2D checker;\n"
    "varying vec4 tint;\n"
    "varying vec4 projected;\n"
    "void main() {\n"
    "  tint = textureLod(checker, gl_MultiTexCoord0.st, 2.0);\n"
    "  projected = vec4(gl_MultiTexCoord0.st * 2.0, 0.0, 1.0) * (1.0 + gl_MultiTexCoord0.s);\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* lod_fs =
    "#version 130\n"
    "uniform sampler2D checker;\n"
    "varying vec4 tint;\n"
    "varying vec4 projected;\n"
    "void main() { gl_FragColor = 0.5 * tint + 0.5 * textureProj(checker, projected); }\n";

static const char* grid_vs =
    "varying vec2 uv;\n"
    "void main() { uv = gl_MultiTexCoord0.st; gl_Position = ftransform(); }\n";
static const char* grid_fs =
    "uniform sampler2DShadow depth;\n"
    "varying vec2 uv;\n"
    "void main() {\n"
    "  vec2 g = abs(fract(uv * 6.0 - 0.5) - 0.5) / fwidth(uv * 6.0);\n"
    "  float line = 1.0 - clamp(min(g.x, g.y), 0.0, 1.0);\n"
    "  float lit = shadow2D(depth, vec3(uv, 0.5)).r;\n"
    "  gl_FragColor = vec4(mix(vec3(0.2, 0.3, 0.6) * (0.4 + 0.6 * lit), vec3(1.0), line), 1.0);\n"
    "}\n";

void init(void) {
  static GLubyte checker[64 * 64 * 4], face[8 * 8 * 4];
  static GLfloat depths[16 * 16];
  int x, y, f;
  for (y = 0; y < 64; ++y)
    for (x = 0; x < 64; ++x) {
      GLubyte* p = checker + 4 * (y * 64 + x);
      const int on = ((x / 8) + (y / 8)) % 2;
      p[0] = on ? 230 : 30;
      p[1] = on ? 200 : 60;
      p[2] = on ? 40 : 140;
      p[3] = 255;
    }
  glGenTextures(3, textures);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

  glBindTexture(GL_TEXTURE_CUBE_MAP, textures[1]);
  for (f = 0; f < 6; ++f) {
    for (y = 0; y < 8; ++y)
      for (x = 0; x < 8; ++x) {
        GLubyte* p = face + 4 * (y * 8 + x);
        p[0] = (GLubyte)(40 * f + 20);
        p[1] = (GLubyte)(x * 30);
        p[2] = (GLubyte)(y * 30);
        p[3] = 255;
      }
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, face);
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  for (y = 0; y < 16; ++y)
    for (x = 0; x < 16; ++x) depths[y * 16 + x] = (x - 8) * (x - 8) + (y - 8) * (y - 8) < 30 ? 0.25f : 0.75f;
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glActiveTexture(GL_TEXTURE0);

  floor_program = program(floor_vs, floor_fs);
  cube_program = program(cube_vs, cube_fs);
  lod_program = program(lod_vs, lod_fs);
  grid_program = program(grid_vs, grid_fs);
  glUseProgram(grid_program);
  glUniform1i(glGetUniformLocation(grid_program, "depth"), 1);
  glUseProgram(cube_program);
  glUniform1i(glGetUniformLocation(cube_program, "sky"), 0);
  glUseProgram(0);
  print_errors("init");
}

static void cell(int k) {
  glViewport((k % 2) * 200, (k / 2) * 200, 200, 200);
}

static void quad(float z0, float z1) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(-1, -1, z0);
  glTexCoord2f(1, 0);
  glVertex3f(1, -1, z0);
  glTexCoord2f(1, 1);
  glVertex3f(1, 1, z1);
  glTexCoord2f(0, 1);
  glVertex3f(-1, 1, z1);
  glEnd();
}

void display(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
  glMatrixMode(GL_MODELVIEW);

  cell(0);
  glLoadIdentity();
  glTranslatef(0, -0.6f, -2.5f);
  glRotatef(-70, 1, 0, 0);
  glScalef(2, 4, 1);
  glUseProgram(floor_program);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  quad(0, 0);

  cell(1);
  glLoadIdentity();
  glTranslatef(0, 0, -3);
  glRotatef(25, 0, 1, 0);
  glUseProgram(cube_program);
  quad(0, 0);

  cell(2);
  glLoadIdentity();
  glTranslatef(0, 0, -2.2f);
  glUseProgram(lod_program);
  quad(0, 0);

  cell(3);
  glLoadIdentity();
  glTranslatef(0, 0, -2.4f);
  glRotatef(-40, 1, 0, 0);
  glUseProgram(grid_program);
  quad(0, 0);
  glUseProgram(0);
  print_errors("display");
}

int main(int argc, char** argv) {
  struct window w = {400, 400, 24, 8, 0};
  return run_window(argc, argv, w, init, display);
}
