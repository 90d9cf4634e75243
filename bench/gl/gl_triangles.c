/* The GL benchmark's client: an OSMesa program, built against Debian's Mesa, that draws
 * `count` random triangles with legs of `size` pixels at W×H — depth test, smooth colours — from
 * a vertex buffer object or through glBegin/glEnd, and prints the median time of a frame (clear,
 * draw, glFinish). gl_bench.cpp runs the same binary on Mesa and on Facet's drop-in libraries.
 * Mode `textured` draws from the vertex buffer with a 64 × 64 texture too, bilinear, modulating
 * the colours. Mode `glsl` draws it with a GLSL program instead of fixed function: a passthrough
 * vertex shader with a colour varying; mode `phong`, with per-fragment Blinn–Phong lighting from
 * four lights (normals made from the texture coordinates). The GLSL modes print the time that
 * compiling and linking their program took too.
 *
 *   gl_triangles [--count N] [--size PX] [--width W] [--height H] [--frames F]
 *                [--mode vbo|immediate|textured|glsl|phong]
 */
#define _POSIX_C_SOURCE 199309L
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct vertex {
  GLfloat x, y, z;
  GLubyte r, g, b, a;
  GLfloat s, t;
};

static unsigned int seed = 1u;
static float random01(void) {
  seed = seed * 1664525u + 1013904223u;
  return (float)(seed >> 8) / 16777216.0f;
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The GLSL modes' programs. */
static const char* const passthrough_vertex =
    "#version 130\n"
    "uniform mat4 mvp;\n"
    "in vec3 position;\n"
    "in vec4 color;\n"
    "out vec4 v_color;\n"
    "void main() {\n"
    "  gl_Position = mvp * vec4(position, 1.0);\n"
    "  v_color = color;\n"
    "}\n";
static const char* const passthrough_fragment =
    "#version 130\n"
    "in vec4 v_color;\n"
    "void main() { gl_FragColor = v_color; }\n";
static const char* const phong_vertex =
    "#version 130\n"
    "uniform mat4 mvp;\n"
    "in vec3 position;\n"
    "in vec4 color;\n"
    "in vec2 st;\n"
    "out vec4 v_color;\n"
    "out vec3 v_position, v_normal;\n"
    "void main() {\n"
    "  gl_Position = mvp * vec4(position, 1.0);\n"
    "  v_position = position;\n"
    "  v_normal = vec3(st - 0.5, 1.0);\n"
    "  v_color = color;\n"
    "}\n";
static const char* const phong_fragment =
    "#version 130\n"
    "uniform vec3 light_position[4];\n"
    "uniform vec3 light_color[4];\n"
    "uniform vec3 eye;\n"
    "in vec4 v_color;\n"
    "in vec3 v_position, v_normal;\n"
    "void main() {\n"
    "  vec3 n = normalize(v_normal), v = normalize(eye - v_position);\n"
    "  vec3 c = 0.1 * v_color.rgb;\n"
    "  for (int k = 0; k < 4; ++k) {\n"
    "    vec3 l = normalize(light_position[k] - v_position);\n"
    "    vec3 h = normalize(l + v);\n"
    "    float d = max(dot(n, l), 0.0), s = pow(max(dot(n, h), 0.0), 32.0);\n"
    "    c += light_color[k] * (d * v_color.rgb + s);\n"
    "  }\n"
    "  gl_FragColor = vec4(c, v_color.a);\n"
    "}\n";

static GLuint shader(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  GLint ok = 0;
  glShaderSource(s, 1, &source, NULL);
  glCompileShader(s);
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, NULL, log);
    fprintf(stderr, "gl_triangles: %s", log);
    exit(1);
  }
  return s;
}

/* Compiles and links the mode's program, makes it current with its uniforms, and returns how
 * long compiling and linking took, in seconds. */
static double use_program(int phong, int width, int height, struct vertex* v) {
  const double start = now();
  const GLuint p = glCreateProgram();
  GLint ok = 0, k;
  double took;
  glAttachShader(p, shader(GL_VERTEX_SHADER, phong ? phong_vertex : passthrough_vertex));
  glAttachShader(p, shader(GL_FRAGMENT_SHADER, phong ? phong_fragment : passthrough_fragment));
  glLinkProgram(p);
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  took = now() - start;
  if (!ok) {
    fprintf(stderr, "gl_triangles: the program does not link\n");
    exit(1);
  }
  glUseProgram(p);
  {
    /* glOrtho(0, width, 0, height, -1, 1), column by column. */
    const GLfloat mvp[16] = {2.0f / (float)width, 0, 0, 0, 0, 2.0f / (float)height, 0, 0,
                             0, 0, -1, 0, -1, -1, 0, 1};
    glUniformMatrix4fv(glGetUniformLocation(p, "mvp"), 1, GL_FALSE, mvp);
  }
  if (phong) {
    const GLfloat lights[4][3] = {{0, 0, 400}, {1920, 0, 300}, {0, 1080, 500}, {1920, 1080, 200}};
    const GLfloat colors[4][3] = {{0.6f, 0.3f, 0.3f}, {0.3f, 0.6f, 0.3f}, {0.3f, 0.3f, 0.6f},
                                  {0.4f, 0.4f, 0.4f}};
    glUniform3fv(glGetUniformLocation(p, "light_position"), 4, &lights[0][0]);
    glUniform3fv(glGetUniformLocation(p, "light_color"), 4, &colors[0][0]);
    glUniform3f(glGetUniformLocation(p, "eye"), (float)width / 2, (float)height / 2, 1000);
  }
  k = glGetAttribLocation(p, "position");
  glEnableVertexAttribArray((GLuint)k);
  glVertexAttribPointer((GLuint)k, 3, GL_FLOAT, GL_FALSE, sizeof *v, (const GLvoid*)0);
  k = glGetAttribLocation(p, "color");
  glEnableVertexAttribArray((GLuint)k);
  glVertexAttribPointer((GLuint)k, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof *v,
                        (const GLvoid*)(3 * sizeof(GLfloat)));
  if (phong) {
    k = glGetAttribLocation(p, "st");
    glEnableVertexAttribArray((GLuint)k);
    glVertexAttribPointer((GLuint)k, 2, GL_FLOAT, GL_FALSE, sizeof *v,
                          (const GLvoid*)(3 * sizeof(GLfloat) + 4));
  }
  return took;
}

static int compare(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char** argv) {
  int count = 100000, width = 1920, height = 1080, frames = 9, i, f, vbo = 1, textured = 0;
  int glsl = 0, phong = 0;
  double compile = 0;
  float size = 10;
  struct vertex* v;
  double* times;
  GLubyte* buffer;
  OSMesaContext context;
  for (i = 1; i + 1 < argc; i += 2) {
    if (!strcmp(argv[i], "--count")) count = atoi(argv[i + 1]);
    else if (!strcmp(argv[i], "--size")) size = (float)atof(argv[i + 1]);
    else if (!strcmp(argv[i], "--width")) width = atoi(argv[i + 1]);
    else if (!strcmp(argv[i], "--height")) height = atoi(argv[i + 1]);
    else if (!strcmp(argv[i], "--frames")) frames = atoi(argv[i + 1]);
    else if (!strcmp(argv[i], "--mode")) {
      vbo = strcmp(argv[i + 1], "immediate") != 0;
      textured = strcmp(argv[i + 1], "textured") == 0;
      phong = strcmp(argv[i + 1], "phong") == 0;
      glsl = phong || strcmp(argv[i + 1], "glsl") == 0;
    }
    else {
      fprintf(stderr, "gl_triangles: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (count < 1 || width < 1 || height < 1 || frames < 1 || !(size > 0)) {
    fprintf(stderr, "gl_triangles: counts and sizes must be positive\n");
    return 2;
  }
  v = malloc(sizeof *v * 3 * (size_t)count);
  times = malloc(sizeof *times * (size_t)frames);
  buffer = malloc((size_t)width * (size_t)height * 4);
  context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!v || !times || !buffer || !context ||
      !OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, width, height)) {
    fprintf(stderr, "gl_triangles: no context\n");
    return 1;
  }
  /* Right triangles with legs `size`, anywhere in the window, at random depths and colours. */
  for (i = 0; i < count; ++i) {
    const float x = random01() * ((float)width - size), y = random01() * ((float)height - size);
    const float z = random01() * 2.0f - 1.0f;
    const float corner[3][2] = {{x, y}, {x + size, y}, {x, y + size}};
    const float st[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    int k;
    for (k = 0; k < 3; ++k) {
      struct vertex* p = &v[3 * i + k];
      p->x = corner[k][0];
      p->y = corner[k][1];
      p->z = z;
      p->r = (GLubyte)(random01() * 255.0f);
      p->g = (GLubyte)(random01() * 255.0f);
      p->b = (GLubyte)(random01() * 255.0f);
      p->a = 255;
      p->s = st[k][0];
      p->t = st[k][1];
    }
  }
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  if (vbo) {
    GLuint b;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof *v * 3 * (size_t)count), v, GL_STATIC_DRAW);
  }
  if (glsl) {
    compile = use_program(phong, width, height, v);
  } else if (vbo) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof *v, (const GLvoid*)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof *v, (const GLvoid*)(3 * sizeof(GLfloat)));
  }
  if (textured) {
    static GLubyte checker[64 * 64 * 3];
    GLuint t;
    for (i = 0; i < 64 * 64; ++i) {
      const GLubyte c = (GLubyte)((((i % 64) / 8 + (i / 64) / 8) % 2) ? 255 : 80);
      checker[3 * i] = c;
      checker[3 * i + 1] = (GLubyte)(255 - c / 2);
      checker[3 * i + 2] = c;
    }
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, sizeof *v, (const GLvoid*)(3 * sizeof(GLfloat) + 4));
  }
  for (f = 0; f < frames; ++f) {
    const double start = now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (vbo) {
      glDrawArrays(GL_TRIANGLES, 0, 3 * count);
    } else {
      glBegin(GL_TRIANGLES);
      for (i = 0; i < 3 * count; ++i) {
        glColor4ubv(&v[i].r);
        glVertex3fv(&v[i].x);
      }
      glEnd();
    }
    glFinish();
    times[f] = now() - start;
  }
  qsort(times, (size_t)frames, sizeof *times, compare);
  printf("%.3f ms/frame  %s", 1000.0 * times[frames / 2], (const char*)glGetString(GL_RENDERER));
  if (glsl) printf("  compile and link %.2f ms", 1000.0 * compile);
  printf("\n");
  OSMesaDestroyContext(context);
  return glGetError() == GL_NO_ERROR ? 0 : 1;
}
